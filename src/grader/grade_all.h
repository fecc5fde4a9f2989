#pragma once
// Batch grading: every submission in a folder (each a subfolder or a .zip) graded by
// grade() on a pool of threads, into one gradebook row per student.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grader/grade.h"
#include "grader/report.h"

namespace dgp::grader {

struct BatchOptions {
  std::filesystem::path submissions_dir;  // holds one subfolder or .zip per student
  int jobs = 1;                           // submissions graded at the same time
  std::string track = "student";
  std::string only;  // glob on test ids, as GradeOptions::only
  // Scratch; each submission gets its own subfolder. Empty: a fresh temporary directory,
  // removed afterwards.
  std::filesystem::path work_dir;
  // When set, each student's results.json is written to out_dir/STUDENT/results.json.
  std::optional<std::filesystem::path> out_dir;
  // Grades one submission; grade() unless a test substitutes it. Called from the pool's
  // threads, so it must be thread-safe.
  std::function<GradeReport(const GradeOptions& options)> grade = grader::grade;
  // Called after each submission, under a lock (one call at a time), from a pool thread;
  // it must not throw.
  std::function<void(const GradebookRow& row, std::size_t done, std::size_t total)> on_done;
};

// The submissions in `dir`: its subfolders and .zip files (hidden entries skipped),
// sorted by name. \throw IOError when dir is not a readable directory [O(n log n)].
std::vector<std::filesystem::path> list_submissions(const std::filesystem::path& dir);

// The student's name for a submission: the folder name, or the zip's name without .zip.
std::string student_name(const std::filesystem::path& submission);

// Grades every submission of options.submissions_dir with options.jobs threads and returns
// one row per submission, in list_submissions() order. A submission whose grading throws
// becomes a row with status "error: ..." and never stops the batch. \throw IOError when
// the folder cannot be listed or work_dir/out_dir cannot be created; InvalidInput for
// jobs < 1.
std::vector<GradebookRow> grade_all(const BatchOptions& options);

}  // namespace dgp::grader
