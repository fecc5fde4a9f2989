#pragma once
// A toy instructor tree for the student release's tests: two parts the framework does not
// know (T8 and T9), each a student file, its reference, a handout, a contract header and a
// catalog with a hidden test, committed in a fresh git repository.

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "release/student.h"
#include "release/student_process.h"

namespace dgp::release::test {

namespace fs = std::filesystem;

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The reference body the leak checks look for (over the 40 tokens of a leak).
inline const std::string kToyReferenceBody = R"({
  if (n < 0) return -1;
  int total = 0;
  for (int i = 1; i <= n; ++i) total += i * i + 3 * i;
  return total - n;
})";

// Lists both parts, in a table and in an ordered list with a continuation line.
inline const std::string kToyHandoutsReadme =
    "# Handouts\n\n| handout | part |\n| --- | --- |\n| [`T8-toy.md`](T8-toy.md) | lengths |\n"
    "| [`T9-toy.md`](T9-toy.md) | areas |\n\nOrder:\n\n1. **T8** first.\n   Prerequisites: none.\n"
    "2. **T9**, areas, after T8.\n3. Later: T80, not a part.\n";

inline void git(const fs::path& tree, const std::string& args) {
  const ProcessResult result =
      run_process({"sh", "-c", "git -c user.name=t -c user.email=t@example.org " + args}, tree);
  INFO("git " << args << ": " << result.output);
  REQUIRE(result.exit_code == 0);
}

struct ToyTree {
  ScratchDir dir{"dgp-release-toy"};
  fs::path tree = dir.path() / "instructor";
  fs::path out = dir.path() / "release";
  ReleaseSource source;

  // `grader`: a fake `dgp` that writes results.json with the given score for one test.
  fs::path fake_grader(double score) const {
    const fs::path script = dir.path() / ("grade-" + std::to_string(int(score)) + ".sh");
    write_text(script,
               "#!/bin/sh\n# dgp grade --submission DIR --results-json FILE\n"
               "printf '{\"score\": " +
                   std::to_string(score) +
                   ", \"tests\": [{\"number\": \"T9.toy.visible\", \"score\": " +
                   std::to_string(score) + ", \"output\": \"not implemented\"}]}' > \"$5\"\n");
    fs::permissions(script, fs::perms::owner_all);
    return script;
  }

  ToyTree() {
    write_text(tree / "README.md",
               "# Toy\n\n```sh\n./lab\n```\n\nA toy course. Its instructor tree has more. The "
               "stubs throw.\n\n## For students\n\n**Your files.** Named by the release.\n\n"
               "**Grade yourself.** Run `./lab`; the handout is `handouts/T9-toy.md`.\n\n"
               "## For instructors\n\nSecret notes: `reference/toy.cpp`.\n");
    write_text(tree / "src/release/student_readme.md",
               read_text(fs::path(DGP_SOURCE_DIR) / "src/release/student_readme.md"));
    write_text(tree / "src/release/student_instructor_only.txt",
               read_text(fs::path(DGP_SOURCE_DIR) / "src/release/student_instructor_only.txt"));
    write_text(tree / "src/release/student_tree/.github/workflows/classroom.yml", "on: push\n");
    write_text(tree / "src/assignment/toy.h", "int toy_area(int n);\n");
    write_text(tree / "student/toy.cpp",
               "namespace dgp::student {\nint toy_area(int n) { throw n; }\n}\n");
    write_text(tree / "student/toy8.cpp",
               "namespace dgp::student {\nint toy_length(int n) { throw n; }\n}\n");
    write_text(
        tree / "reference/toy.cpp",
        "namespace dgp::reference {\n// sums\nint toy_area(int n) " + kToyReferenceBody + "\n}\n");
    write_text(tree / "reference/toy8.cpp",
               "namespace dgp::reference {\nint toy_length(int n) { return n; }\n}\n");
    write_text(tree / "reference/grading/toy_hidden.cpp", "// T9.toy.secret\n");
    write_text(tree / "handouts/T9-toy.md", "# T9\nSee T9.toy.visible.\n");
    write_text(tree / "handouts/T8-toy.md", "# T8\n");
    write_text(tree / "scenes/toy8.json", "{\"algorithm\": \"toy_length\"}\n");
    write_text(tree / "handouts/README.md", kToyHandoutsReadme);
    write_text(tree / "scenes/README.md",
               "# Scenes\n\n| scene | what |\n| --- | --- |\n| `toy8.json` | lengths |\n"
               "| `other.json` | T80's, kept |\n");
    write_text(tree / "tests/expected/T9.toy.visible.json", "{}\n");
    source.tree = tree;
    source.functions = {{"toy_length", "T8"}, {"toy_area", "T9"}};
    source.tests = {{"T9.toy.visible", "T9", true},
                    {"T9.toy.secret", "T9", false},
                    {"T8.toy.after", "T8", false}};
    git(tree, "init -q");
    git(tree, "add -A");
    git(tree, "commit -qm toy");
  }
};

}  // namespace dgp::release::test
