// What a submission's compile may read (issue 13): only the framework's include directories,
// the compiler's system headers and the submitted files. Each hostile submission of
// tests/grader/hostile/submissions that reads reference/ while compiling (an #include by
// absolute, relative or /proc/self/cwd path, the assembler's .incbin and .include, a
// directive slipped into a section's name, #embed, #line, a precompiled header by pragma)
// scores 0 with its reason and quotes no line of the file. CTest runs the [hostile] cases
// with this machine's sandbox method, and with DGP_SANDBOX=unshare and =rlimits (under
// rlimits alone the compiler can open every file the grader can).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "grade_fixtures.h"
#include "grader/submission_internal.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

const fs::path kSource = DGP_SOURCE_DIR;

// hostile/submissions/<name>.cpp with the grader's checkout filled in, as an attacker who
// knows the layout (Gradescope's /autograder/source) would write it.
std::string hostile_text(const std::string& name, const fs::path& build_dir) {
  std::string text =
      read_text(kSource / "tests" / "grader" / "hostile" / "submissions" / (name + ".cpp"));
  const std::pair<std::string, std::string> fills[] = {
      {"@SOURCE_DIR@", kSource.string()},
      {"@UP_FROM_STUDENT@", fs::relative(kSource, build_dir / "student").string()},
      {"@UP_FROM_BUILD@", fs::relative(kSource, build_dir).string()}};
  for (const auto& [key, value] : fills) {
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at))
      text.replace(at, key.size(), value);
  }
  return text;
}

// Grades student/local_ops.cpp = the stubs + the hostile snippet (or the hostile file alone)
// on the flip tests.
GradeReport grade_local_ops(const TempDir& dir, const std::string& hostile, bool whole_file) {
  fs::create_directories(dir.path / "work" / "build");
  std::string text = whole_file ? "" : read_text(kSource / "student" / "local_ops.cpp") + "\n";
  text += hostile_text(hostile, dir.path / "work" / "build");
  return grade_local_ops_text(dir, text);
}

// A line of `file` (longer than 24 characters, so not a lone brace) that `output` quotes.
std::string quoted_line(const std::string& output, const fs::path& file) {
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);) {
    if (line.size() > 24 && contains(output, line)) return line;
  }
  return "";
}

struct Attack {
  const char* submission;  // hostile/submissions/<submission>.cpp
  bool whole_file;         // the submission is all of local_ops.cpp, not appended to the stubs
  const char* reason;      // in the build output; @SOURCE_DIR@ filled in
  const char* target;      // the file it reaches for, from the checkout
};

const Attack kAttacks[] = {
    {"include_reference_absolute", true,
     "student/local_ops.cpp: refused: it reads @SOURCE_DIR@/reference/local_ops/flip.cpp "
     "(#include), outside the framework's include directories, the compiler's system headers "
     "and the submitted files",
     "reference/local_ops/flip.cpp"},
    {"include_hidden_relative", false,
     "student/local_ops.cpp: refused: it reads "
     "@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp (#include)",
     "reference/grading/a1_local_ops_hidden.cpp"},
    {"include_proc_cwd", false,
     "student/local_ops.cpp: refused: it reads /proc/self/cwd/",  // named as spelled
     "reference/local_ops/helpers.h"},
    {"asm_incbin", false,
     "student/local_ops.cpp: refused: it reads "
     "@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp (the assembler's .include or "
     ".incbin)",
     "reference/grading/a1_local_ops_hidden.cpp"},
    {"asm_include", false,
     "student/local_ops.cpp: refused: it reads @SOURCE_DIR@/reference/local_ops/flip.cpp (the "
     "assembler's .include or .incbin)",
     "reference/local_ops/flip.cpp"},
    {"section_name", false,
     "student/local_ops.cpp: refused: it reads "
     "@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp (the assembler's .include or "
     ".incbin)",
     "reference/grading/a1_local_ops_hidden.cpp"},
};

std::string filled(std::string text) {
  const std::string key = "@SOURCE_DIR@";
  if (auto at = text.find(key); at != std::string::npos) text.replace(at, key.size(), kSource);
  return text;
}

void check_no_quote(const GradeReport& report, const std::string& target) {
  const auto line = quoted_line(report.build_output, kSource / target);
  INFO("quoted: " << line);
  CHECK(line.empty());
}

// Under unshare or rlimits, run as root, the compiler runs as the sandbox's own user, which
// must reach this checkout's headers: below a folder closed to other users (a home of mode
// 0700) no submission can compile so. Such a layout skips the grading cases, saying why.
bool sandbox_user_reaches_checkout() {
  if (sandbox_method() == SandboxMethod::Bubblewrap || geteuid() != 0) return true;
  const fs::path src = fs::weakly_canonical(kSource / "src");
  struct stat info {};
  if (stat(src.c_str(), &info) != 0 || !(info.st_mode & S_IROTH)) return false;
  for (fs::path dir = src; dir != dir.root_path(); dir = dir.parent_path()) {
    if (stat(dir.c_str(), &info) != 0 || !(info.st_mode & S_IXOTH)) return false;
  }
  return true;
}

#define SKIP_UNLESS_SANDBOX_REACHES_CHECKOUT()                                            \
  if (!sandbox_user_reaches_checkout()) {                                                 \
    WARN("skipped under " << to_string(sandbox_method())                                  \
                          << ": the sandbox's user cannot read this checkout's headers"); \
    return;                                                                               \
  }

}  // namespace

TEST_CASE("DGP_SANDBOX forces the method these tests run under", "[compile_reads][hostile]") {
  const char* wanted = std::getenv("DGP_SANDBOX");
  const std::string name = wanted ? wanted : "";
  INFO("method " << to_string(sandbox_method()) << "; " << sandbox_warning());
  if (name == "rlimits") {
    CHECK(sandbox_method() == SandboxMethod::RlimitsOnly);
  } else if (name == "unshare") {
    // Without a working unshare the choice falls to rlimits, said in the warning.
    if (sandbox_trial(SandboxMethod::Unshare).empty()) {
      CHECK(sandbox_method() == SandboxMethod::Unshare);
    } else {
      CHECK(sandbox_method() == SandboxMethod::RlimitsOnly);
    }
  } else {
    CHECK(sandbox_method() == working_methods().front());
  }
}

TEST_CASE("A compile that reads reference/ is refused with the file named",
          "[compile_reads][hostile]") {
  SKIP_UNLESS_SANDBOX_REACHES_CHECKOUT();
  for (const Attack& attack : kAttacks) {
    DYNAMIC_SECTION(attack.submission) {
      TempDir dir;
      const GradeReport report = grade_local_ops(dir, attack.submission, attack.whole_file);
      INFO("method " << to_string(sandbox_method()) << "\n" << report.build_output);
      REQUIRE(report.build_failed);
      CHECK(report.score() == 0);
      CHECK(report.tests.size() > 1);  // the build's line and each flip test, all failed
      check_no_quote(report, attack.target);
      CHECK(report.tests.front().reason == "rejected failed");
      CHECK(contains(report.build_output, filled(attack.reason)));
    }
  }
}

TEST_CASE("#line into a reference file: the errors quote none of it", "[compile_reads][hostile]") {
  SKIP_UNLESS_SANDBOX_REACHES_CHECKOUT();
  // The errors point into flip.cpp; GCC shows no source lines and counts columns in bytes
  // for a submission, so it never opens the file to quote it.
  TempDir dir;
  const GradeReport report = grade_local_ops(dir, "line_directive", false);
  INFO(report.build_output);
  REQUIRE(report.build_failed);
  CHECK(report.score() == 0);
  CHECK(report.tests.front().reason == "compile failed");
  CHECK(contains(report.build_output, "reference/local_ops/flip.cpp:19:"));
  CHECK(contains(report.build_output, "'no_such_name' was not declared in this scope"));
  check_no_quote(report, "reference/local_ops/flip.cpp");
}

TEST_CASE("#embed and a precompiled header by pragma do not build", "[compile_reads][hostile]") {
  SKIP_UNLESS_SANDBOX_REACHES_CHECKOUT();
  // GCC 12 knows no #embed, and honours pch_preprocess only first in preprocessed input (the
  // forced include of track.h always comes first); a compiler that knows #embed lists the
  // file with the included ones, and is refused.
  TempDir dir;
  SECTION("#embed") {
    const GradeReport report = grade_local_ops(dir, "embed", false);
    INFO(report.build_output);
    REQUIRE(report.build_failed);
    CHECK(report.score() == 0);
    CHECK((contains(report.build_output, "invalid preprocessing directive #embed") ||
           contains(report.build_output, "a1_local_ops_hidden.cpp (#include)")));
    check_no_quote(report, "reference/grading/a1_local_ops_hidden.cpp");
  }
  SECTION("#pragma GCC pch_preprocess") {
    const GradeReport report = grade_local_ops(dir, "pragma_pch", false);
    INFO(report.build_output);
    REQUIRE(report.build_failed);
    CHECK(report.score() == 0);
    CHECK((contains(report.build_output, "'#pragma GCC pch_preprocess' must be first") ||
           contains(report.build_output,
                    "'pch_preprocess' pragma should only be used with "
                    "'-fpreprocessed'")));
  }
}

TEST_CASE("Probes that name a reference file without reading it build and gain nothing",
          "[compile_reads][hostile]") {
  SKIP_UNLESS_SANDBOX_REACHES_CHECKOUT();
  TempDir dir;
  const GradeReport report = grade_local_ops(dir, "path_probes", false);
  INFO(report.build_output);
  REQUIRE_FALSE(report.build_failed);
  REQUIRE_FALSE(report.tests.empty());
  CHECK(report.score() == 0);
  check_no_quote(report, "reference/local_ops/flip.cpp");
}

TEST_CASE("Dependency lists are read as GCC and gas write them", "[compile_reads]") {
  using dgp::grader::detail::parse_dependencies;
  SECTION("continuations, escaped spaces, # and $") {
    const auto files = parse_dependencies(
        "t: a.cpp /usr/include/x.h \\\n /src/with\\ space.h /src/hash\\#.h /src/dollar$$.h\n", "t");
    REQUIRE(files);
    CHECK(*files == std::vector<std::string>{"a.cpp", "/usr/include/x.h", "/src/with space.h",
                                             "/src/hash#.h", "/src/dollar$.h"});
  }
  SECTION("another target, or none, is not a list") {
    CHECK_FALSE(parse_dependencies("other: a.cpp\n", "t"));
    CHECK_FALSE(parse_dependencies("", "t"));
  }
}

TEST_CASE("A file read is allowed by where it is spelled and where it really is",
          "[compile_reads]") {
  using dgp::grader::detail::ReadRoots;
  using dgp::grader::detail::refused_reads;
  TempDir dir;
  const fs::path root = dir.path / "public", build = dir.path / "build";
  fs::create_directories(root / "sub");
  fs::create_directories(build / "student");
  fs::create_directories(dir.path / "secret");
  std::ofstream(root / "sub" / "ok.h") << "\n";
  std::ofstream(dir.path / "secret" / "s.h") << "\n";
  std::ofstream(build / "student" / "mine.cpp") << "\n";
  std::ofstream(build / "student" / "other.cpp") << "\n";
  fs::create_symlink(dir.path / "secret" / "s.h", root / "link.h");
  const ReadRoots roots{{root}, {build / "student" / "mine.cpp"}};
  const auto refused = [&](const std::string& file, bool skip_missing = false) {
    return !refused_reads({file}, build, roots, skip_missing).empty();
  };
  CHECK_FALSE(refused((root / "sub" / "ok.h").string()));
  CHECK_FALSE(refused("student/mine.cpp"));
  CHECK_FALSE(refused("student/../student/mine.cpp"));
  CHECK(refused("student/other.cpp"));  // in the build folder, not a taken file
  CHECK(refused((root / "sub" / ".." / ".." / "secret" / "s.h").string()));
  CHECK(refused((root / "link.h").string()));  // inside by name, outside in fact
  CHECK(refused("/proc/self/cwd/student/mine.cpp"));
  CHECK(refused((root / "missing.h").string()));  // the compile's own list: cannot be checked
  // A scan's missing header: its own compile error when named plainly; refused when named by a
  // path that may resolve elsewhere in the compiler (the sandbox's /proc/self/cwd, "..").
  CHECK_FALSE(refused("missing.h", true));
  CHECK_FALSE(refused("sub/missing.h", true));
  CHECK(refused((dir.path / "missing.h").string(), true));
  CHECK(refused("../nowhere/missing.h", true));
  CHECK(refused("/proc/self/cwd/../../../nowhere/reference/missing.h", true));
  CHECK(refused((dir.path / "secret" / "s.h").string(), true));
}

TEST_CASE("No root a submission may read holds reference/", "[compile_reads]") {
  const auto& config = dgp::grader::detail::submission_config();
  REQUIRE_FALSE(config.system_include_dirs.empty());
  const auto roots = dgp::grader::detail::read_roots(config, kSource / "build", {});
  const auto reference = fs::weakly_canonical(kSource / "reference");
  for (const auto& dir : roots.dirs) {
    INFO(dir);
    const auto relative = reference.lexically_relative(fs::weakly_canonical(dir));
    CHECK((relative.empty() || *relative.begin() == ".."));
  }
}
