// The batch gradebook: CSV as RFC 4180 writes it.
#include <algorithm>
#include <sstream>

#include "grader/report.h"
#include "grader/report_detail.h"

namespace dgp::grader {
namespace {

bool starts_with(const std::string& text, std::string_view prefix) {
  return text.rfind(prefix, 0) == 0;
}

// Assignment columns in order of first appearance over all rows; an assignment worth no
// points anywhere (grade()'s "build" check) gets none.
std::vector<std::string> assignment_columns(const std::vector<GradebookRow>& rows) {
  std::vector<std::string> columns;
  for (const GradebookRow& row : rows)
    for (const TestResult& test : row.report.tests)
      if (test.max_score > 0 &&
          std::find(columns.begin(), columns.end(), test.assignment) == columns.end())
        columns.push_back(test.assignment);
  return columns;
}

std::string csv_row(const GradebookRow& row, const std::vector<std::string>& columns) {
  std::string line = csv_field(row.report.submission);
  const bool is_error = starts_with(row.status, "error");
  // Appended piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "," + std::string.
  line += ',';
  if (!is_error) line += format_points(row.report.score());
  line += ',';
  if (!is_error) line += format_points(row.report.max_score());
  const std::vector<AssignmentTotal> totals = assignment_totals(row.report);
  for (const std::string& column : columns) {
    auto it = std::find_if(totals.begin(), totals.end(),
                           [&](const AssignmentTotal& t) { return t.assignment == column; });
    line += ',';
    if (it != totals.end()) line += format_points(it->score);
  }
  line += ',';
  line += csv_field(row.status);
  line += "\r\n";
  return line;
}

}  // namespace

std::string csv_field(std::string_view text) {
  // A spreadsheet runs a cell that starts with one of these as a formula (OWASP's CSV
  // injection advice): a leading ' makes it text. Student names are folder names.
  const bool is_formula =
      !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
  std::string cell;  // appended piecewise: GCC 12 -O3 warns falsely (-Wrestrict) on "'" + string
  if (is_formula) cell += '\'';
  cell += text;
  const bool needs_quotes = cell.find_first_of(",\"\r\n") != std::string::npos ||
                            (!cell.empty() && (cell.front() == ' ' || cell.back() == ' '));
  if (!needs_quotes) return cell;
  std::string out = "\"";
  for (const char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string grading_status(const GradeReport& report) {
  if (!report.build_failed) return "graded";
  // grade() names the failed step in the build test's reason: "compile failed", "link
  // failed", "rejected failed" (symbol check) or "intake failed" (no usable files).
  for (const TestResult& test : report.tests) {
    if (test.assignment != "build") continue;
    if (starts_with(test.reason, "rejected") || starts_with(test.reason, "intake"))
      return "rejected";
  }
  return starts_with(report.build_output, "rejected") ? "rejected" : "did not compile";
}

void write_gradebook_csv(const std::vector<GradebookRow>& rows, const std::filesystem::path& path) {
  const std::vector<std::string> columns = assignment_columns(rows);
  std::string text = "student,total,max";
  for (const std::string& column : columns) {
    text += ',';
    text += csv_field(column);
  }
  text += ",status\r\n";
  for (const GradebookRow& row : rows) text += csv_row(row, columns);
  detail::write_file_atomically(path, text);
}

void write_gradebook_csv(const std::vector<GradeReport>& reports,
                         const std::filesystem::path& path) {
  std::vector<GradebookRow> rows;
  rows.reserve(reports.size());
  for (const GradeReport& report : reports) rows.push_back({report, grading_status(report)});
  write_gradebook_csv(rows, path);
}

}  // namespace dgp::grader
