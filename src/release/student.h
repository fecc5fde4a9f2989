#pragma once
// `dgp release student --out DIR`: the students' starter tree, written from the last commit
// of the instructor's tree, then checked in a scratch copy (student_check.cpp, leaks.h).
// The parts come from the framework's tables (assignment_functions(), the catalog) and the
// files of student/, so a new part joins the release with no change here.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace dgp::release {

// What becomes of the parts not chosen with --assignments.
enum class OthersMode {
  Absent,   // their handouts and scenes are left out (their stub file stays: see README)
  Present,  // shipped like the chosen ones
};

struct StudentReleaseOptions {
  std::filesystem::path out;
  std::vector<std::string> assignments;  // "A1", "A6"; empty: every part
  OthersMode others = OthersMode::Absent;
  bool force = false;            // write into a non-empty DIR (its old content is removed)
  bool skip_build = false;       // leak checks on the files only: no build, no graded run
  bool full_check = false;       // also `./lab test` in the scratch copy (a second full build)
  std::filesystem::path grader;  // the dgp that grades the stubs (the command: itself)
};

// One assignment function of the framework's list, and its part ("flip_edge", "A1").
struct PartFunction {
  std::string name;
  std::string assignment;
};
// One test of the instructor's catalog (hidden ones included).
struct CatalogTest {
  std::string id;          // "A1.flip.interior"
  std::string assignment;  // "A1", or "A1x" for its extra credit
  bool visible = true;
};

// What a release is made from: a git work tree and the tables of its framework.
struct ReleaseSource {
  std::filesystem::path tree;
  std::vector<PartFunction> functions;
  std::vector<CatalogTest> tests;
};
// The tree this dgp was built from.
std::filesystem::path instructor_tree();
// The tree at `tree` with this build's tables: assignment_functions() and the catalog of
// this (instructor's) build, hidden tests included.
ReleaseSource instructor_source(const std::filesystem::path& tree);

// One assignment part: its id, its student file (the one defining its functions), whether
// it was chosen.
struct ReleasePart {
  std::string assignment;    // "A2"
  std::string student_file;  // "student/subdivision.cpp"
  std::string contract;      // "src/assignment/subdivision.h", "" if there is none
  std::string handout;       // "handouts/A2-subdivision.md", "" if there is none
  bool chosen = true;
};

struct ReleasePlan {
  std::vector<ReleasePart> parts;
  std::vector<std::string> files;  // relative paths of the last commit to copy, sorted
  // With the others absent: the parts not chosen ("A2") and the files left out with them.
  std::vector<std::string> absent;
  std::vector<std::string> left_out;
};

// Parts of `source`, in the functions' order. \throw InvalidInput when a function is
// defined in no student file.
std::vector<ReleasePart> release_parts(const ReleaseSource& source,
                                       const std::vector<std::string>& tracked_files);

// The files of the release. \throw InvalidInput for an unknown assignment (naming the
// known ones).
ReleasePlan plan_student_release(const ReleaseSource& source, const StudentReleaseOptions& options);

// The file a release of some parts only carries so that its catalog holds only their tests
// (src/grader/core.cmake reads it): the chosen assignments, one a line.
inline constexpr const char* kReleasedAssignmentsFile = "src/grader/released_assignments.txt";

// `markdown` (a README.md of the release) without the table rows and list items about an
// absent part: those whose first mention of a part (its id as a word: "A2" or "A2x", not
// "A26") or of a file left out with it (its path from the README's folder, or its file
// name) is not of a chosen part. Ordered lists are renumbered.
std::string without_absent_parts(const std::string& markdown,
                                 const std::vector<std::string>& chosen,
                                 const std::vector<std::string>& absent,
                                 const std::vector<std::string>& left_out_names);

// The text the release's `file` (a README.md of plan.files) gets: the committed one, passed
// through without_absent_parts() when a file was left out beside it.
std::string released_readme(const std::filesystem::path& tree, const ReleasePlan& plan,
                            const std::string& file);

// `dgp release student`: refuses bad input (InvalidInput, exit 2), writes options.out,
// checks it and prints each step on `log`. Returns 0, or 1 when a check failed (each
// failure printed, naming the file).
int make_student_release(const ReleaseSource& source, const StudentReleaseOptions& options,
                         std::ostream& log);

}  // namespace dgp::release
