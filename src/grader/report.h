#pragma once
// Report formats for a GradeReport: the terminal table, Gradescope's results.json, JUnit
// XML, and the batch gradebook CSV.

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "grader/results.h"

namespace dgp::grader {

// Per-test rows and per-assignment totals; ANSI colour when `colour` (a terminal).
void print_table(const GradeReport& report, std::ostream& out, bool colour);

// Gradescope's results.json: score, tests (name, number, score, max_score, status,
// output, visibility), and the build output. Written to a temporary file and renamed, so a
// reader never sees half a file. \throw IOError naming the file.
void write_results_json(const GradeReport& report, const std::filesystem::path& path);

// JUnit XML: one testsuite per assignment, one testcase per test, failure text = output.
void write_junit(const GradeReport& report, const std::filesystem::path& path);

// One row per report: student, total, max, then one column per assignment, then the
// status (grading_status below).
void write_gradebook_csv(const std::vector<GradeReport>& reports,
                         const std::filesystem::path& path);

// --- Additions (batch grading and tests) ------------------------------------------------

// One assignment's share of a report, in the order assignments first appear in it.
struct AssignmentTotal {
  std::string assignment;  // "A1"
  double score = 0;
  double max_score = 0;
  std::size_t tests = 0;
  std::size_t passed = 0;
  double seconds = 0;
};
// The per-assignment totals of `report` [O(tests x assignments)].
std::vector<AssignmentTotal> assignment_totals(const GradeReport& report);

// A gradebook line: the report (for an error, only `submission` is meaningful) and its
// status: "graded", "did not compile", "rejected" or "error: ...".
struct GradebookRow {
  GradeReport report;
  std::string status;
};

// The status of a report that grade() returned: "graded" unless the build failed, then
// "rejected" when the submission was refused, else "did not compile".
std::string grading_status(const GradeReport& report);

// The gradebook: header "student,total,max,A1,...,status" (assignments in order of first
// appearance across the rows), one CRLF-terminated row per entry, fields quoted as RFC 4180
// asks. Written atomically like results.json. \throw IOError naming the file.
void write_gradebook_csv(const std::vector<GradebookRow>& rows, const std::filesystem::path& path);

// `text` as one RFC 4180 field: a leading =, +, -, @, tab or CR gets a ' before it (so a
// spreadsheet shows it as text instead of running a formula); then quoted, with quotes
// doubled, when it holds a comma, quote, CR, LF or a leading or trailing space [O(n)].
std::string csv_field(std::string_view text);

// Points for people: 2 -> "2", 1.5 -> "1.5", 1/3 -> "0.33" [O(1)].
std::string format_points(double points);

}  // namespace dgp::grader
