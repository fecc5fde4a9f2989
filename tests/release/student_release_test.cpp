// dgp release student: the release of this tree is clean (CI), each kind of leak planted in
// a copy is caught naming its file, a toy part joins the release and its checks with no
// change to the release code, and bad input is refused before anything is written.
#include <sstream>

#include <catch2/catch.hpp>

#include "mesh/errors.h"
#include "release/leaks.h"
#include "release/student.h"
#include "student_fixture.h"

namespace dgp::release::test {
namespace {

bool names(const std::vector<Leak>& leaks, const std::string& file) {
  for (const Leak& leak : leaks) {
    if (leak.file == file) return true;
  }
  return false;
}

std::string listed(const std::vector<Leak>& leaks) {
  std::string text;
  for (const Leak& leak : leaks) text += to_string(leak) + "\n";
  return text;
}

StudentReleaseOptions quick_options(const fs::path& out, const fs::path& grader) {
  StudentReleaseOptions options;
  options.out = out;
  options.skip_build = true;
  options.grader = grader;
  return options;
}

}  // namespace

TEST_CASE("release of this tree: no leak, a README for students, the stubs grade at 0",
          "[release][ci]") {
  ScratchDir dir("dgp-release-test");
  std::ostringstream log;
  const ReleaseSource source = instructor_source(DGP_SOURCE_DIR);
  const int code = make_student_release(source, quick_options(dir.path() / "out", DGP_PATH), log);
  INFO(log.str());
  CHECK(code == 0);
  CHECK(!fs::exists(dir.path() / "out/reference"));
  CHECK(!fs::exists(dir.path() / "out/src/release"));
  CHECK(fs::exists(dir.path() / "out/lab"));
  CHECK(log.str().find("hidden test id (0 ids)") == std::string::npos);
  const std::string readme = read_text(dir.path() / "out/README.md");
  for (const PartFunction& function : source.functions) {
    INFO(function.assignment);
    CHECK(readme.find("| " + function.assignment + " |") != std::string::npos);
  }
}

TEST_CASE("toy part: joins the release and the leak checks with no change to release code",
          "[release]") {
  ToyTree toy;
  std::ostringstream log;

  SECTION("all parts") {
    REQUIRE(make_student_release(toy.source, quick_options(toy.out, toy.fake_grader(0)), log) == 0);
    CHECK(fs::exists(toy.out / "student/toy.cpp"));
    CHECK(!fs::exists(toy.out / kReleasedAssignmentsFile));  // every part: the whole catalog
    CHECK(read_text(toy.out / "handouts/README.md") == kToyHandoutsReadme);
    CHECK(fs::exists(toy.out / "handouts/T9-toy.md"));
    CHECK(fs::exists(toy.out / "handouts/T8-toy.md"));
    CHECK(fs::exists(toy.out / ".github/workflows/classroom.yml"));
    CHECK(!fs::exists(toy.out / "reference"));
    CHECK(!fs::exists(toy.out / "src/release"));
    const std::string readme = read_text(toy.out / "README.md");
    CHECK(
        readme.find("| T9 | `student/toy.cpp` | `handouts/T9-toy.md` | `src/assignment/toy.h` |") !=
        std::string::npos);
    CHECK(readme.find("instructor") == std::string::npos);
    CHECK(readme.find("Secret notes") == std::string::npos);
    CHECK(log.str().find("no hidden test id (2 ids): ok") != std::string::npos);
  }
  SECTION("others absent: their stub file stays, their handout and scenes go") {
    StudentReleaseOptions options = quick_options(toy.out, toy.fake_grader(0));
    options.assignments = {"T9"};
    REQUIRE(make_student_release(toy.source, options, log) == 0);
    CHECK(fs::exists(toy.out / "student/toy8.cpp"));
    CHECK(!fs::exists(toy.out / "handouts/T8-toy.md"));
    CHECK(!fs::exists(toy.out / "scenes/toy8.json"));
    CHECK(fs::exists(toy.out / "handouts/T9-toy.md"));
    const std::string readme = read_text(toy.out / "README.md");
    CHECK(readme.find("| T8 |") == std::string::npos);
    CHECK(readme.find("Not released yet: T8.") != std::string::npos);
    CHECK(read_text(toy.out / kReleasedAssignmentsFile).find("\nT9\n") != std::string::npos);
    CHECK(read_text(toy.out / kReleasedAssignmentsFile).find("T8") == std::string::npos);
    CHECK(read_text(toy.out / "handouts/README.md") ==
          "# Handouts\n\n| handout | part |\n| --- | --- |\n| [`T9-toy.md`](T9-toy.md) | areas |\n"
          "\nOrder:\n\n1. **T9**, areas, after T8.\n2. Later: T80, not a part.\n");
    const std::string scenes = read_text(toy.out / "scenes/README.md");
    CHECK(scenes.find("toy8.json") == std::string::npos);
    CHECK(scenes.find("| `other.json` | T80's, kept |") != std::string::npos);
  }
  SECTION("others present") {
    StudentReleaseOptions options = quick_options(toy.out, toy.fake_grader(0));
    options.assignments = {"T9"};
    options.others = OthersMode::Present;
    REQUIRE(make_student_release(toy.source, options, log) == 0);
    CHECK(fs::exists(toy.out / "handouts/T8-toy.md"));
    CHECK(fs::exists(toy.out / "scenes/toy8.json"));
    CHECK(!fs::exists(toy.out / kReleasedAssignmentsFile));
    CHECK(read_text(toy.out / "handouts/README.md") == kToyHandoutsReadme);
  }
  SECTION("stubs that do not grade at 0 fail the release") {
    CHECK(make_student_release(toy.source, quick_options(toy.out, toy.fake_grader(1)), log) == 1);
    CHECK(log.str().find("the stubs scored 1") != std::string::npos);
  }
  SECTION("a reference body committed into a student file fails the release, naming it") {
    write_text(toy.tree / "student/toy.cpp",
               "namespace dgp::student {\nint toy_area(int n) " + kToyReferenceBody + "\n}\n");
    git(toy.tree, "commit -qam leak");
    CHECK(make_student_release(toy.source, quick_options(toy.out, toy.fake_grader(0)), log) == 1);
    CHECK(log.str().find("student/toy.cpp: holds the body of toy_area (reference/toy.cpp") !=
          std::string::npos);
  }
  INFO(log.str());
}

TEST_CASE("leak checks: each kind planted in a copy is caught, naming the file", "[release]") {
  ToyTree toy;
  std::ostringstream log;
  REQUIRE(make_student_release(toy.source, quick_options(toy.out, toy.fake_grader(0)), log) == 0);
  const fs::path& copy = toy.out;

  SECTION("a file of reference/, under its name or another") {
    CHECK(find_reference_files(copy, toy.tree).empty());
    write_text(copy / "reference/grading/toy_hidden.cpp", "// T9.toy.secret\n");
    write_text(copy / "src/notes.cpp", read_text(toy.tree / "reference/toy8.cpp"));
    const std::vector<Leak> leaks = find_reference_files(copy, toy.tree);
    INFO(listed(leaks));
    CHECK(names(leaks, "reference/grading/toy_hidden.cpp"));
    CHECK(names(leaks, "src/notes.cpp"));
  }
  SECTION("a reference body, reformatted and commented, in any text file") {
    const std::vector<ReferenceBody> bodies = reference_bodies(toy.tree);
    REQUIRE(bodies.size() == 1);  // toy_length's body is below the threshold
    CHECK(bodies[0].function == "toy_area");
    CHECK(find_reference_bodies(copy, bodies).empty());
    write_text(copy / "student/toy.cpp",
               "int toy_area(int n) {\n  if (n < 0)\n    return -1;\n  int total = 0;  // mine\n  "
               "for (int i = 1; i <= n; "
               "++i)\n    total += i * i + 3 * i;\n  /* done */ return total - n;\n}\n");
    write_text(copy / "handouts/T9-toy.md",
               "```cpp\nint f(int n) " + kToyReferenceBody + "\n```\n");
    const std::vector<Leak> leaks = find_reference_bodies(copy, bodies);
    INFO(listed(leaks));
    CHECK(names(leaks, "student/toy.cpp"));
    CHECK(names(leaks, "handouts/T9-toy.md"));
  }
  SECTION("a hidden test id in a doc, but not a visible id that extends it") {
    const std::vector<std::string> hidden = {"T9.toy.secret", "T9.toy.vis"};
    CHECK(find_test_ids(copy, hidden).empty());  // T9.toy.visible is not T9.toy.vis
    write_text(copy / "handouts/T9-toy.md", "Hidden: T9.toy.secret.\n");
    const std::vector<Leak> leaks = find_test_ids(copy, hidden);
    INFO(listed(leaks));
    REQUIRE(leaks.size() == 1);
    CHECK(leaks[0].file == "handouts/T9-toy.md");
  }
  SECTION("a reference symbol in a built object") {
    const fs::path build = toy.dir.path() / "build";
    write_text(build / "clean.cpp",
               "namespace dgp::student { int toy_area(int n) { return n; } }\n");
    write_text(build / "leak.cpp",
               "namespace dgp::reference { int toy_area(int n); }\n"
               "int call(int n) { return dgp::reference::toy_area(n); }\n");
    fs::create_directories(build / "objects");
    for (const char* stem : {"clean", "leak"}) {
      const std::string name = stem;
      const ProcessResult compiled =
          run_process({DGP_CXX, "-c", name + ".cpp", "-o", "objects/" + name + ".o"}, build);
      INFO(compiled.output);
      REQUIRE(compiled.exit_code == 0);
    }
    const std::vector<Leak> leaks = find_reference_symbols(build);
    INFO(listed(leaks));
    REQUIRE(leaks.size() == 1);
    CHECK(leaks[0].file == "objects/leak.o");
    CHECK(leaks[0].what == "uses dgp::reference::toy_area(int)");
  }
}

TEST_CASE("bad input: refused before anything is written", "[release]") {
  ToyTree toy;
  std::ostringstream log;
  StudentReleaseOptions options = quick_options(toy.out, toy.fake_grader(0));

  SECTION("a non-empty folder, unless --force") {
    write_text(toy.out / "keep.txt", "mine\n");
    CHECK_THROWS_WITH(make_student_release(toy.source, options, log),
                      Catch::Contains("exists and is not empty") && Catch::Contains("--force"));
    CHECK(read_text(toy.out / "keep.txt") == "mine\n");
    options.force = true;
    CHECK(make_student_release(toy.source, options, log) == 0);
    CHECK(!fs::exists(toy.out / "keep.txt"));
  }
  SECTION("the instructor's tree or one of its folders, even with --force") {
    options.out = toy.dir.path();
    options.force = true;
    CHECK_THROWS_AS(make_student_release(toy.source, options, log), InvalidInput);
    CHECK(fs::exists(toy.tree / "reference/toy.cpp"));
    options.out = toy.tree / "handouts";
    CHECK_THROWS_WITH(make_student_release(toy.source, options, log),
                      Catch::Contains("is a folder of the instructor's tree"));
    CHECK(fs::exists(toy.tree / "handouts/T9-toy.md"));
  }
  SECTION("an unknown assignment") {
    options.assignments = {"T9", "A42"};
    CHECK_THROWS_WITH(make_student_release(toy.source, options, log),
                      Catch::Contains("unknown assignment 'A42'") && Catch::Contains("T8, T9"));
    CHECK(!fs::exists(toy.out));
  }
  SECTION("uncommitted changes to reference/, unless --force (then warned)") {
    write_text(toy.tree / "reference/toy8.cpp", "// edited\n");
    CHECK_THROWS_WITH(make_student_release(toy.source, options, log),
                      Catch::Contains("reference/ has uncommitted changes") &&
                          Catch::Contains("reference/toy8.cpp") && Catch::Contains("--force"));
    CHECK(!fs::exists(toy.out));
    options.force = true;
    CHECK(make_student_release(toy.source, options, log) == 0);
    CHECK(log.str().find("warning: reference/ has uncommitted changes ( M reference/toy8.cpp): "
                         "the release is made from the last commit, without them") !=
          std::string::npos);
  }
  SECTION("a new file in reference/, not committed yet") {
    write_text(toy.tree / "reference/grading/new_hidden.cpp", "// T9.toy.new\n");
    CHECK_THROWS_WITH(make_student_release(toy.source, options, log),
                      Catch::Contains("?? reference/grading/new_hidden.cpp"));
    CHECK(!fs::exists(toy.out));
  }
}

}  // namespace dgp::release::test
