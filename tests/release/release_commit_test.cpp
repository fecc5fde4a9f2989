// What both releases share: they are made from the last commit (uncommitted edits never
// reach the Gradescope bundle), uncommitted changes to reference/ are refused unless
// --force, and a release of some parts lists only those (its catalog, its READMEs).
#include <algorithm>
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/catalog.h"
#include "mesh/errors.h"
#include "release/autograder.h"
#include "release/student.h"
#include "student_fixture.h"

namespace dgp::release::test {
namespace {

// The toy tree with what the bundle stages (autograder_internal.h), committed.
void add_bundle_files(ToyTree& toy) {
  for (const char* file : {"CMakeLists.txt", "CMakePresets.json", "lab"}) {
    write_text(toy.tree / file, std::string("# committed ") + file + "\n");
  }
  for (const char* file :
       {"setup.sh", "run_autograder", "finish_results.cmake", "autograder.conf", "README.md"}) {
    write_text(toy.tree / "src/release/gradescope" / file, std::string("# ") + file + "\n");
  }
  git(toy.tree, "add -A");
  git(toy.tree, "commit -qm bundle");
}

std::string unzipped(const fs::path& zip, const std::string& file) {
  const ProcessResult result = run_process({"unzip", "-p", zip.string(), file}, zip.parent_path());
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  return result.output;
}

}  // namespace

TEST_CASE("autograder bundle: made from the last commit, not the working tree", "[release]") {
  ToyTree toy;
  add_bundle_files(toy);
  AutograderOptions options;
  options.tree = toy.tree;
  options.out = toy.dir.path() / "bundle.zip";
  std::ostringstream log;

  SECTION("edits and new files outside reference/ are left out") {
    write_text(toy.tree / "student/toy.cpp", "// not committed\n");
    write_text(toy.tree / "src/new_file.cpp", "// untracked\n");
    write_text(toy.tree / "CMakeLists.txt", "# edited\n");
    write_autograder_bundle(options, log);
    CHECK(unzipped(options.out, "student/toy.cpp") ==
          "namespace dgp::student {\nint toy_area(int n) { throw n; }\n}\n");
    CHECK(unzipped(options.out, "CMakeLists.txt") == "# committed CMakeLists.txt\n");
    CHECK(unzipped(options.out, "reference/toy8.cpp").find("toy_length") != std::string::npos);
    CHECK(run_process({"unzip", "-l", options.out.string(), "src/new_file.cpp"}, toy.tree)
              .exit_code != 0);
    CHECK(log.str().find("from the last commit") != std::string::npos);
  }
  SECTION("uncommitted changes to reference/: refused, or warned with --force") {
    write_text(toy.tree / "reference/toy8.cpp", "// edited\n");
    CHECK_THROWS_WITH(write_autograder_bundle(options, log),
                      Catch::StartsWith("dgp release autograder: reference/ has uncommitted "
                                        "changes ( M reference/toy8.cpp)") &&
                          Catch::Contains("--force"));
    CHECK(!fs::exists(options.out));
    options.force = true;
    write_autograder_bundle(options, log);
    CHECK(log.str().find("warning: reference/ has uncommitted changes") != std::string::npos);
    CHECK(unzipped(options.out, "reference/toy8.cpp").find("toy_length") != std::string::npos);
  }
  SECTION("a tree that is no git work tree is refused") {
    options.tree = toy.dir.path() / "not-git";
    fs::create_directories(options.tree / "reference");
    CHECK_THROWS_AS(write_autograder_bundle(options, log), InvalidInput);
    CHECK(!fs::exists(options.out));
  }
}

TEST_CASE("released assignments: the catalog keeps the chosen parts and their extra credit",
          "[release]") {
  CHECK(grader::is_released("A1", ""));
  CHECK(grader::is_released("A1", "A1"));
  CHECK(grader::is_released("A1x", "A1"));
  CHECK(grader::is_released("A6", "A1,A6"));
  CHECK_FALSE(grader::is_released("A2", "A1,A6"));
  CHECK_FALSE(grader::is_released("A2x", "A1,A6"));
  CHECK_FALSE(grader::is_released("A1", "A11"));
  CHECK_FALSE(grader::is_released("A11", "A1"));
  CHECK_FALSE(grader::is_released("A1y", "A1"));
}

TEST_CASE("READMEs of a release of some parts: rows and items of the others go", "[release]") {
  SECTION("ids as whole words, extra credit, continuation lines, renumbering") {
    const std::string text =
        "Intro names T8 in prose: kept.\n\n| a | b |\n| --- | --- |\n| T8 | x |\n| T80 | y |\n"
        "| T8x | z |\n| T9 after T8 | w |\n\n- T8 item\n  continued, about T9\n- kept item\n\n"
        "1. one (T8)\n2. two\n   more\n3. `gone.json`, for T9\n4. four\n";
    CHECK(without_absent_parts(text, {"T9"}, {"T8"}, {"gone.json"}) ==
          "Intro names T8 in prose: kept.\n\n| a | b |\n| --- | --- |\n| T80 | y |\n"
          "| T9 after T8 | w |\n\n- kept item\n\n1. two\n   more\n2. four\n");
    CHECK(without_absent_parts(text, {"T8", "T9"}, {}, {}) == text);
  }
  SECTION("this tree released with each part alone") {
    const ReleaseSource source = instructor_source(DGP_SOURCE_DIR);
    StudentReleaseOptions options;
    std::vector<std::string> parts;
    for (const PartFunction& function : source.functions) {
      if (std::find(parts.begin(), parts.end(), function.assignment) == parts.end()) {
        parts.push_back(function.assignment);
      }
    }
    REQUIRE(parts.size() > 1);
    for (const std::string& alone : parts) {
      INFO("released alone: " << alone);
      options.assignments = {alone};
      const ReleasePlan plan = plan_student_release(source, options);
      REQUIRE(plan.absent.size() == parts.size() - 1);
      for (const char* readme : {"handouts/README.md", "scenes/README.md"}) {
        INFO(readme);
        const std::string text = released_readme(source.tree, plan, readme);
        for (const std::string& part : plan.absent) {
          INFO(part);
          CHECK(text.find("**" + part) == std::string::npos);
        }
        for (const std::string& file : plan.left_out) {
          INFO(file);
          CHECK(text.find("`" + fs::path(file).filename().string() + "`") == std::string::npos);
        }
      }
      // Its own handout's row and course-order item stay, renumbered first.
      const std::string handouts = released_readme(source.tree, plan, "handouts/README.md");
      for (const ReleasePart& part : plan.parts) {
        if (part.chosen) {
          REQUIRE(!part.handout.empty());
          CHECK(handouts.find("`" + fs::path(part.handout).filename().string() + "`") !=
                std::string::npos);
        }
      }
      CHECK(handouts.find("\n1. **" + alone) != std::string::npos);
    }
  }
}

}  // namespace dgp::release::test
