#pragma once
// What grading produces: one TestResult per graded test and a GradeReport per submission.
// Written by the judge (grade.h), read by the report formats (report.h) and batch grading.

#include <string>
#include <vector>

namespace dgp::grader {

// Gradescope's visibilities: shown at once, never shown to the student, or shown after the
// due date.
enum class Visibility { Visible, Hidden, AfterDueDate };
const char* to_string(Visibility visibility);  // "visible", "hidden", "after_due_date"

struct TestResult {
  std::string id;          // "A1.flip.interior"
  std::string assignment;  // "A1"
  std::string title;       // "flip_edge: interior edge of a triangle mesh"
  Visibility visibility = Visibility::Visible;
  double score = 0;
  double max_score = 0;
  bool passed = false;
  // One short phrase for the table: "passed", "not implemented", "timed out after 5 s",
  // "killed by SIGSEGV", "mesh differs", "refused, reference did not", ...
  std::string reason;
  // The full feedback shown to the student: what differs, in plain words, the seed, and
  // the replay command. Never anything the student's process printed as a verdict.
  std::string output;
  double seconds = 0;  // wall-clock time of this test, runner launch included
};

struct GradeReport {
  std::string submission;  // a label: the folder name, or "working tree"
  std::string track;       // "student" or "reference"
  std::vector<TestResult> tests;
  // Set when the submission did not compile or was rejected; tests then holds the visible
  // "compiles" test at 0 and every other test at 0 with reason "did not compile".
  bool build_failed = false;
  std::string build_output;           // the compiler's first errors, or the rejection
  std::vector<std::string> warnings;  // e.g. "sandbox: bubblewrap missing, rlimits only"
  double seconds = 0;

  double score() const;
  double max_score() const;
};

}  // namespace dgp::grader
