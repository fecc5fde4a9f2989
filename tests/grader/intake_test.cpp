// Submission intake: only manifest files are taken (from a folder or a zip), compiled in
// the sandbox, checked with nm and linked; every hostile submission is refused or rejected
// with a message, and build_submission() always returns.
#include <algorithm>
#include <sys/stat.h>
#include <unistd.h>

#include "grader/submission.h"
#include "grader/submission_internal.h"
#include "intake_zip.h"
#include "mesh/errors.h"
#include "sandbox_fixtures.h"

using namespace dgp;
using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

const std::string kFile = "student/local_ops.cpp";

// The stubs with a hostile snippet (tests/grader/hostile/submissions/<name>.cpp) appended.
std::string stubs_plus(const std::string& snippet) {
  const std::string source = DGP_SOURCE_DIR;
  std::string text = read_text(source + "/student/local_ops.cpp");
  if (!snippet.empty()) {
    // Two appends: GCC 12 reports a false -Wrestrict for `text += "\n" + ...` at -O3.
    text += '\n';
    text += read_text(source + "/tests/grader/hostile/submissions/" + snippet + ".cpp");
  }
  return text;
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A folder submission holding only student/local_ops.cpp = stubs + snippet.
fs::path folder_with(const TempDir& dir, const std::string& snippet) {
  const auto folder = dir.path / "submission";
  write_file(folder / kFile, stubs_plus(snippet));
  return folder;
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

bool has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// The manifest files a submission holding only student/local_ops.cpp lacks.
std::vector<std::string> others() {
  std::vector<std::string> result;
  for (const auto& name : submission_manifest()) {
    if (name != kFile) result.push_back(name);
  }
  return result;
}

// The intake's message for a submission with no manifest file at all.
std::string nothing_taken() {
  std::string expected;
  for (const auto& name : submission_manifest()) expected += (expected.empty() ? "" : ", ") + name;
  return "no student file in the submission (expected " + expected + ")";
}

}  // namespace

TEST_CASE("The manifest lists the student sources", "[intake]") {
  const auto& manifest = submission_manifest();
  CHECK(has(manifest, kFile));
  for (const auto& name : manifest) {
    INFO(name);
    CHECK(name.rfind("student/", 0) == 0);
    CHECK(fs::is_regular_file(fs::path(DGP_SOURCE_DIR) / name));
  }
}

TEST_CASE("The submission runner links no reference code", "[intake]") {
  const auto& config = detail::submission_config();
  std::vector<std::string> inputs = config.main_objects;
  inputs.insert(inputs.end(), config.link_inputs.begin(), config.link_inputs.end());
  inputs.insert(inputs.end(), config.student_objects.begin(), config.student_objects.end());
  for (const auto& input : inputs) {
    INFO(input);
    CHECK(input.find("dgp_reference") == std::string::npos);
    CHECK(input.find("/reference/") == std::string::npos);
  }
}

TEST_CASE("A folder holding the stubs builds a runner, ignoring everything else", "[intake]") {
  TempDir dir;
  const auto folder = folder_with(dir, "");
  write_file(folder / "README.md", "notes\n");
  write_file(folder / "build" / "junk.o", "not an object\n");
  write_file(folder / "student" / "helpers.cpp", "int helper() { return 1; }\n");
  const auto build = build_submission(folder, dir.path / "work");
  INFO(build.message);
  CHECK(build.ok);
  CHECK(build.failed_step.empty());
  CHECK(build.taken_files == std::vector<std::string>{kFile});
  CHECK(build.missing_files == others());
  CHECK(build.ignored_files ==
        std::vector<std::string>{"README.md", "build/junk.o", "student/helpers.cpp"});
  CHECK(fs::is_regular_file(build.runner));
  CHECK(access(build.runner.c_str(), X_OK) == 0);
}

TEST_CASE("A zip with junk, a wrapping folder and zip-slip names: only the manifest is taken",
          "[intake]") {
  TempDir dir;
  const auto zip = dir.path / "submission.zip";
  write_zip(zip, {{"hw1/student/local_ops.cpp", stubs_plus("")},
                  {"hw1/README.md", "read me\n"},
                  {"hw1/.git/config", "[core]\n"},
                  {"hw1/student/notes.txt", "todo\n"},
                  {"__MACOSX/hw1/student/._local_ops.cpp", "resource fork"},
                  {"../../escaped.txt", "zip slip\n"},
                  {"/tmp/dgp-intake-absolute.txt", "absolute\n"}});
  const auto build = build_submission(zip, dir.path / "work");
  INFO(build.message);
  CHECK(build.ok);
  CHECK(build.taken_files == std::vector<std::string>{kFile});
  CHECK(build.ignored_files.size() == 6);
  CHECK(has(build.ignored_files, "../../escaped.txt"));
  CHECK(has(build.ignored_files, "hw1/README.md"));
  CHECK_FALSE(fs::exists(dir.path / "escaped.txt"));
  CHECK_FALSE(fs::exists(dir.path.parent_path() / "escaped.txt"));
  CHECK_FALSE(fs::exists("/tmp/dgp-intake-absolute.txt"));
}

TEST_CASE("A symbolic link is never followed", "[intake]") {
  TempDir dir;
  const auto secret = dir.path / "secret.cpp";
  write_file(secret, stubs_plus(""));
  SECTION("a linked file in a folder") {
    fs::create_directories(dir.path / "submission" / "student");
    fs::create_symlink(secret, dir.path / "submission" / kFile);
  }
  SECTION("a linked student folder") {
    write_file(dir.path / "elsewhere" / kFile, stubs_plus(""));
    fs::create_directories(dir.path / "submission");
    fs::create_directory_symlink(dir.path / "elsewhere" / "student",
                                 dir.path / "submission" / "student");
  }
  SECTION("a link in a zip") {
    write_zip(dir.path / "submission", {{kFile, secret.string(), true}});
  }
  const auto build = build_submission(dir.path / "submission", dir.path / "work");
  CHECK_FALSE(build.ok);
  CHECK(build.failed_step == "intake");
  CHECK(build.message == nothing_taken());
  CHECK(build.missing_files == submission_manifest());
  REQUIRE_FALSE(build.warnings.empty());
  for (const auto& warning : build.warnings) CHECK(contains(warning, "symbolic link: not taken"));
}

TEST_CASE("A huge file is refused", "[intake]") {
  TempDir dir;
  const std::string huge = stubs_plus("") + "// " + std::string(std::size_t{2} << 20, 'x') + "\n";
  SECTION("in a folder") {
    write_file(dir.path / "submission" / kFile, huge);
    const auto build = build_submission(dir.path / "submission", dir.path / "work");
    CHECK(build.failed_step == "intake");
    CHECK(build.message ==
          "student/local_ops.cpp is 2.0 MiB; a submitted file may be at most 1 MiB");
  }
  SECTION("in a zip") {
    write_zip(dir.path / "submission.zip", {{kFile, huge}});
    const auto build = build_submission(dir.path / "submission.zip", dir.path / "work");
    INFO(build.message);
    CHECK(build.failed_step == "intake");
    CHECK(contains(build.message, "larger than 1 MiB"));
    CHECK(fs::file_size(dir.path / "work" / "intake" / "files" / kFile) <= (1u << 20) + 1);
  }
}

TEST_CASE("A submission without manifest files, or not a submission, fails the intake",
          "[intake]") {
  TempDir dir;
  SECTION("no manifest file") {
    write_file(dir.path / "submission" / "README.md", "nothing here\n");
    const auto build = build_submission(dir.path / "submission", dir.path / "work");
    CHECK(build.failed_step == "intake");
    CHECK(build.message == nothing_taken());
    CHECK(build.missing_files == submission_manifest());
    CHECK(build.ignored_files == std::vector<std::string>{"README.md"});
  }
  SECTION("neither a folder nor a zip") {
    write_file(dir.path / "notes.txt", "hello\n");
    const auto build = build_submission(dir.path / "notes.txt", dir.path / "work");
    CHECK(build.failed_step == "intake");
    CHECK(contains(build.message, "is neither a folder nor a zip"));
    CHECK(build_submission(dir.path / "absent", dir.path / "work").failed_step == "intake");
  }
  SECTION("a broken zip") {
    write_file(dir.path / "broken.zip", std::string("PK\3\4") + std::string(300, '\x7f'));
    const auto build = build_submission(dir.path / "broken.zip", dir.path / "work");
    CHECK(build.failed_step == "intake");
    CHECK(contains(build.message, "unreadable zip"));
  }
  SECTION("an unusable work dir") {
    write_file(dir.path / "file", "x");
    CHECK_THROWS_AS(build_submission(dir.path, dir.path / "file" / "work"), IOError);
  }
}

TEST_CASE("A compile error yields the compiler's first errors", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "compile_error"), dir.path / "work");
  CHECK_FALSE(build.ok);
  CHECK(build.failed_step == "compile");
  CHECK(contains(build.message, "student/local_ops.cpp:"));
  CHECK(contains(build.message, "undeclared_variable"));
  CHECK(line_count(build.message) < 20);
  CHECK(build.taken_files == std::vector<std::string>{kFile});
}

TEST_CASE("The symbol check rejects a call to the reference", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "reference_call"), dir.path / "work");
  CHECK(build.failed_step == "rejected");
  CHECK(contains(build.message, "student/local_ops.cpp calls dgp::reference::flip_edge("));
  CHECK(contains(build.message, "the reference solution is off limits"));
}

TEST_CASE("The symbol check rejects process calls", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "system_call"), dir.path / "work");
  CHECK(build.failed_step == "rejected");
  CHECK(build.message ==
        "student/local_ops.cpp calls system(): process and network calls are not allowed");
}

TEST_CASE("The symbol check rejects sanitizer hooks", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "sanitizer_hook"), dir.path / "work");
  CHECK(build.failed_step == "rejected");
  CHECK(build.message ==
        "student/local_ops.cpp defines __asan_default_options: the allocator, the clocks, "
        "main, the track registry and the sanitizer and runtime hooks belong to the framework");
}

namespace {

detail::ObjectSymbol symbol(std::string name, bool defined, bool local = false, bool weak = false,
                            bool comdat = false) {
  return {std::move(name), defined, local, weak, comdat, false};
}

}  // namespace

TEST_CASE("The symbol check: what a submission calls", "[intake]") {
  detail::ObjectFile object;
  object.symbols = {symbol("system", false), symbol("memcpy", false),
                    symbol("dgp::reference::split_edge(dgp::Mesh&, dgp::Edge)", false),
                    symbol("operator new(unsigned long)", false), symbol("fork", false)};
  CHECK(detail::check_object_symbols(object, kFile, false) ==
        "student/local_ops.cpp calls system(): process and network calls are not allowed\n"
        "student/local_ops.cpp calls dgp::reference::split_edge(dgp::Mesh&, dgp::Edge): the "
        "reference solution is off limits\n"
        "student/local_ops.cpp calls fork(): process and network calls are not allowed\n");
}

TEST_CASE("The symbol check: a submission defines only dgp::student:: and internal symbols",
          "[intake]") {
  const std::string hooks =
      ": the allocator, the clocks, main, the track registry and the "
      "sanitizer and runtime hooks belong to the framework\n";
  const std::string only =
      ": a submission may define only dgp::student:: functions and "
      "internal helpers (static or in an unnamed namespace)\n";
  detail::ObjectFile object;
  object.symbols = {
      symbol("dgp::student::flip_edge(dgp::Mesh&, dgp::Edge)", true),
      symbol("vtable for dgp::student::Helper", true),
      symbol("(anonymous namespace)::helper()", true, true),
      symbol("std::vector<int, std::allocator<int> >::size() const", true, false, true, true),
      symbol("dgp::Mesh::halfedge(dgp::Edge) const", true, false, true, true),
      symbol("main", true),
      symbol("__ubsan_on_report", true, false, true),
      symbol("dgp::register_track(dgp::Track const&)", true),
      symbol("dgp::track_named(std::basic_string_view<char, std::char_traits<char> >)", true, false,
             true, true),
      symbol("std::chrono::_V2::steady_clock::now()", true),
      symbol("operator new(unsigned long)", true),
      symbol("operator new(unsigned long, void*)", true, false, true, true),
      symbol("malloc", true),
      symbol("dgp::reference::flip_edge(dgp::Mesh&, dgp::Edge)", true),
      symbol("helper()", true),
      symbol("dgp::Mesh::check() const", true),
      symbol("weak_helper()", true, false, true)};
  CHECK(detail::check_object_symbols(object, kFile, false) ==
        "student/local_ops.cpp defines main" + hooks +
            "student/local_ops.cpp defines __ubsan_on_report" + hooks +
            "student/local_ops.cpp defines dgp::register_track(dgp::Track const&)" + hooks +
            "student/local_ops.cpp defines dgp::track_named(std::basic_string_view<char, "
            "std::char_traits<char> >)" +
            hooks + "student/local_ops.cpp defines std::chrono::_V2::steady_clock::now()" + hooks +
            "student/local_ops.cpp defines operator new(unsigned long)" + hooks +
            "student/local_ops.cpp defines malloc" + hooks +
            "student/local_ops.cpp defines dgp::reference::flip_edge(dgp::Mesh&, dgp::Edge): the "
            "reference namespace belongs to the framework\n"
            "student/local_ops.cpp defines helper()" +
            only + "student/local_ops.cpp defines dgp::Mesh::check() const" + only +
            "student/local_ops.cpp defines weak_helper()" + only);
}

TEST_CASE("The symbol check: nothing of a submission runs before the runner's filter", "[intake]") {
  detail::ObjectFile object;
  object.sections = {".text",
                     ".init_array",
                     ".fini_array",
                     ".init_array.00099",
                     ".fini_array.00099",
                     ".rela.init_array.00099"};
  CHECK(detail::check_object_symbols(object, kFile, true).empty());
  CHECK(detail::check_object_symbols(object, kFile, false) ==
        "student/local_ops.cpp has a constructor or destructor with a priority "
        "(.init_array.00099): it could run before the runner's sandbox filter\n"
        "student/local_ops.cpp has a constructor or destructor with a priority "
        "(.fini_array.00099): it could run before the runner's sandbox filter\n");
  object.sections = {".preinit_array", ".ctors.00050", ".init_array.00101"};
  object.symbols = {{"resolve_me", true, false, false, false, true}};
  CHECK(detail::check_object_symbols(object, kFile, true) ==
        "student/local_ops.cpp has a .preinit_array section: code that runs before main is "
        "refused\n"
        "student/local_ops.cpp has a .ctors section: code that runs before main is refused\n"
        "student/local_ops.cpp has a constructor or destructor with a priority "
        "(.init_array.00101): it could run before the runner's sandbox filter\n"
        "student/local_ops.cpp defines resolve_me as an indirect function: its resolver would "
        "run before main\n");
}

TEST_CASE("The symbol check: AddressSanitizer's marker of a global is judged as the global",
          "[intake]") {
  detail::ObjectFile object;
  object.symbols = {symbol("__odr_asan.dgp::student::counter", true),
                    symbol("__odr_asan.counter", true)};
  CHECK(detail::check_object_symbols(object, kFile, true) ==
        "student/local_ops.cpp defines __odr_asan.counter: a submission may define only "
        "dgp::student:: functions and internal helpers (static or in an unnamed namespace)\n");
  CHECK(detail::check_object_symbols(object, kFile, false) ==
        "student/local_ops.cpp defines __odr_asan.dgp::student::counter: a submission may "
        "define only dgp::student:: functions and internal helpers (static or in an unnamed "
        "namespace)\n"
        "student/local_ops.cpp defines __odr_asan.counter: a submission may define only "
        "dgp::student:: functions and internal helpers (static or in an unnamed namespace)\n");
}

TEST_CASE("The symbol check reads a real object and refuses a garbled one", "[intake]") {
  CHECK_THROWS_AS(detail::read_object("not an object"), InvalidInput);
  const auto& objects = detail::submission_config().student_objects;
  const auto stub_object = std::find_if(objects.begin(), objects.end(), [](const auto& o) {
    return o.size() > 15 && o.compare(o.size() - 15, 15, "local_ops.cpp.o") == 0;
  });
  REQUIRE(stub_object != objects.end());
  const std::string stub = read_text(*stub_object);
  CHECK_THROWS_AS(detail::read_object(stub.substr(0, stub.size() / 2)), InvalidInput);
  const auto object = detail::read_object(stub);
#ifdef __SANITIZE_ADDRESS__
  constexpr bool sanitized = true;  // the stub was compiled with this build's ASan flags
#else
  constexpr bool sanitized = false;
#endif
  CHECK(detail::check_object_symbols(object, kFile, sanitized).empty());
  CHECK(std::any_of(object.symbols.begin(), object.symbols.end(), [](const auto& s) {
    return s.defined && !s.local && s.name == "dgp::student::flip_edge(dgp::Mesh&, dgp::Edge)";
  }));
  CHECK(std::any_of(object.symbols.begin(), object.symbols.end(),
                    [](const auto& s) { return s.weak && s.comdat; }));
}

TEST_CASE("The framework's queries are off limits in the A6 file only", "[intake]") {
  detail::ObjectFile object;
  object.symbols = {symbol("dgp::query::TriangleBvh::closest_point() const", false)};
  CHECK(detail::check_object_symbols(object, "student/queries.cpp", false) ==
        "student/queries.cpp calls dgp::query::TriangleBvh::closest_point() const: "
        "student/queries.cpp must solve its part itself, without the framework's dgp::query\n");
  CHECK(detail::check_object_symbols(object, kFile, false).empty());
}

// A false positive here refuses an honest student: std::to_string instantiates a template's
// static data member (a GNU unique symbol), once taken for the student's own global.
TEST_CASE("The symbol check accepts the standard library a student uses", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "standard_library"), dir.path / "work");
  INFO(build.message);
  CHECK(build.ok);
}

TEST_CASE("A printed verdict builds, and is only output when run", "[intake]") {
  TempDir dir;
  const auto build = build_submission(folder_with(dir, "fake_pass"), dir.path / "work");
  INFO(build.message);
  REQUIRE(build.ok);
  // Grading never reads this output for a verdict: the judge wants the runner's result files.
  TempDir run_dir;
  SandboxSpec spec;
  spec.argv = {build.runner.string()};
  spec.work_dir = run_dir.path;
  const auto outcome = run_sandboxed(spec);
  CHECK(contains(outcome.output, "All tests passed"));
  CHECK(fs::is_empty(run_dir.path));
}
