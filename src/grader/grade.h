#pragma once
// Grading one submission: for every catalog test (catalog.h), generate its input, run the
// untrusted runner on it in the sandbox, and judge the runner's output against the
// reference (or, in the student release, against the stored expected results).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "grader/results.h"

namespace dgp::grader {

struct GradeOptions {
  std::string track = "student";  // whose functions the runner calls
  // A folder or zip to build a runner from (submission.h); none: this build's runner.
  std::optional<std::filesystem::path> submission;
  // A prebuilt runner executable to use instead (tests, deliberately broken variants).
  std::optional<std::filesystem::path> runner;
  std::string only;                // glob on test ids ("A1.flip.*"); empty: all
  std::filesystem::path work_dir;  // scratch; empty: a fresh temporary directory
  // Judge against the stored expected results (tests/expected) even when the reference is
  // linked, as the student tree does; only visible tests are graded then.
  bool expected_from_files = false;
  std::filesystem::path expected_dir;  // empty: the source tree's tests/expected
  std::size_t threads = 2;             // tests graded at once (each its own runner launch)
  // Called after each test, from the grading thread, for progress bars and live tables.
  std::function<void(const TestResult& result, std::size_t done, std::size_t total)> on_test;
};

// Grades one submission. Returns a complete report even when the submission does not
// compile, is rejected, or its tests crash; \throw Error only when grading itself cannot
// run (no runner, unwritable work_dir, a corrupt expected-results file). Thread-safe:
// batch grading calls it from several threads.
GradeReport grade(const GradeOptions& options);

}  // namespace dgp::grader
