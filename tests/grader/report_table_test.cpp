// The terminal table: every test, per-assignment totals, colour only when asked.
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/report.h"
#include "report_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

std::string table_of(const GradeReport& report, bool colour) {
  std::ostringstream out;
  print_table(report, out, colour);
  return out.str();
}

// The line of `text` that starts (after indentation) with `head`; "" when none does.
std::string line_starting(const std::string& text, const std::string& head) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.find_first_not_of(' ') != std::string::npos &&
        line.compare(line.find_first_not_of(' '), head.size(), head) == 0)
      return line;
  return "";
}

}  // namespace

TEST_CASE("report table: one row per test with its points and reason", "[report]") {
  const std::string table = table_of(sample_report(), false);
  INFO(table);
  CHECK(line_starting(table, "A1.flip.interior ").find("3/3") != std::string::npos);
  CHECK(line_starting(table, "A1.flip.interior ").find("passed") != std::string::npos);
  CHECK(line_starting(table, "A1.split.random ").find("3.5/4") != std::string::npos);
  CHECK(line_starting(table, "A1.split.random ").find("mesh differs") != std::string::npos);
  SECTION("hidden and after-due-date tests are marked, not left out") {
    CHECK(line_starting(table, "A1.flip.boundary (hidden)").find("0/2") != std::string::npos);
    CHECK(line_starting(table, "A2.remesh.sphere (after_due_date)").find("1/4") !=
          std::string::npos);
  }
  SECTION("warnings follow the table") {
    CHECK(table.find("warning: sandbox: bubblewrap missing") != std::string::npos);
  }
}

TEST_CASE("report table: per-assignment totals and the grand total", "[report]") {
  const std::string table = table_of(sample_report(), false);
  INFO(table);
  const std::string a1 = line_starting(table, "A1 total");
  CHECK(a1.find("7.5/10") != std::string::npos);
  CHECK(a1.find("2 of 4 tests passed") != std::string::npos);
  CHECK(line_starting(table, "A2 total").find("1/4") != std::string::npos);
  const std::string total = line_starting(table, "Total");
  CHECK(total.find("8.5/14") != std::string::npos);
  CHECK(total.find("60.7%") != std::string::npos);
}

TEST_CASE("report table: colour only when asked", "[report]") {
  const GradeReport report = sample_report();
  SECTION("plain text for a pipe or a file") {
    CHECK(table_of(report, false).find('\033') == std::string::npos);
  }
  SECTION("green for a pass, red for a fail, yellow for partial points") {
    const std::string table = table_of(report, true);
    CHECK(line_starting(table, "A1.flip.interior").find("\033[32mpassed") != std::string::npos);
    CHECK(line_starting(table, "A1.flip.boundary").find("\033[31mmesh differs") !=
          std::string::npos);
    CHECK(line_starting(table, "A1.split.random").find("\033[33mmesh differs") !=
          std::string::npos);
  }
}

TEST_CASE("report table: student text cannot drive the terminal", "[report]") {
  GradeReport report = build_failed_report();
  report.build_output = "error: \033[2J\033]0;owned\007 cleared";
  report.tests[1].reason = "crashed \033[31m red";
  const std::string table = table_of(report, false);
  INFO(table);
  CHECK(table.find('\033') == std::string::npos);
  CHECK(table.find('\007') == std::string::npos);
  SECTION("the build failure is shown above the table") {
    CHECK(table.find("not graded") != std::string::npos);
    CHECK(table.find("cleared") != std::string::npos);
  }
}

TEST_CASE("report: per-assignment totals in order of first appearance", "[report]") {
  const std::vector<AssignmentTotal> totals = assignment_totals(sample_report());
  REQUIRE(totals.size() == 2);
  CHECK(totals[0].assignment == "A1");
  CHECK(totals[0].score == Approx(7.5));
  CHECK(totals[0].max_score == Approx(10));
  CHECK(totals[0].tests == 4);
  CHECK(totals[0].passed == 2);
  CHECK(totals[1].assignment == "A2");
  CHECK(totals[1].max_score == Approx(4));
  CHECK(assignment_totals(GradeReport{}).empty());
}

TEST_CASE("report: points are printed without noise", "[report]") {
  CHECK(format_points(2) == "2");
  CHECK(format_points(1.5) == "1.5");
  CHECK(format_points(1.0 / 3) == "0.33");
  CHECK(format_points(0) == "0");
  CHECK(format_points(-0.0001) == "0");
  CHECK(format_points(100) == "100");
}
