// The gradebook CSV: RFC 4180 quoting, one row per submission, error rows.
#include <filesystem>

#include <catch2/catch.hpp>

#include "grader/report.h"
#include "report_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;
namespace fs = std::filesystem;

namespace {

// A strict RFC 4180 reader: CRLF records, quoted fields with doubled quotes.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    std::string& field = rows.back().back();
    if (quoted) {
      if (c != '"')
        field += c;
      else if (i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else
        quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      rows.emplace_back(1), ++i;
    } else {
      field += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

}  // namespace

TEST_CASE("csv: fields are quoted exactly when RFC 4180 needs it", "[report]") {
  CHECK(csv_field("alice") == "alice");
  CHECK(csv_field("") == "");
  CHECK(csv_field("smith, john") == "\"smith, john\"");
  CHECK(csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(csv_field("cr\r") == "\"cr\r\"");
  CHECK(csv_field(" padded") == "\" padded\"");
}

TEST_CASE("csv: a cell a spreadsheet would run as a formula is text", "[report]") {
  CHECK(csv_field("=HYPERLINK(\"http://x\")") == "\"'=HYPERLINK(\"\"http://x\"\")\"");
  CHECK(csv_field("+1") == "'+1");
  CHECK(csv_field("-2+3") == "'-2+3");
  CHECK(csv_field("@SUM(A1)") == "'@SUM(A1)");
  CHECK(csv_field("\t=1") == "'\t=1");
  CHECK(csv_field("\r=1") == "\"'\r=1\"");
  CHECK(csv_field("a=b") == "a=b");  // only the first character matters
  CHECK(csv_field("o'brien") == "o'brien");
  SECTION("a student named like a formula, in the gradebook") {
    const fs::path dir = scratch_dir("report-csv-formula");
    GradeReport mallory = sample_report();
    mallory.submission = "=cmd|' /C calc'!A0";
    write_gradebook_csv({{mallory, "graded"}}, dir / "gradebook.csv");
    const auto table = parse_csv(read_text(dir / "gradebook.csv"));
    REQUIRE(table.size() == 2);
    CHECK(table[1][0] == "'=cmd|' /C calc'!A0");
    CHECK(table[1][1] == "8.5");  // points stay numbers
    fs::remove_all(dir);
  }
}

TEST_CASE("csv: one row per submission with per-assignment columns", "[report]") {
  // build_failed_report() has a 0-point "build" test: no column for it.
  const fs::path dir = scratch_dir("report-csv");
  GradeReport odd = sample_report();
  odd.submission = "o'brien, \"pat\"\nsecond line";
  odd.tests.pop_back();  // no A2 test: its column stays empty
  GradeReport error;
  error.submission = "carol";
  const std::vector<GradebookRow> rows = {{sample_report(), "graded"},
                                          {build_failed_report(), "did not compile"},
                                          {odd, "graded"},
                                          {error, "error: grading threw: disk full"}};
  write_gradebook_csv(rows, dir / "gradebook.csv");
  const std::string text = read_text(dir / "gradebook.csv");
  INFO(text);
  const auto table = parse_csv(text);
  REQUIRE(table.size() == 5);
  CHECK(table[0] == std::vector<std::string>{"student", "total", "max", "A1", "A2", "status"});
  CHECK(table[1] == std::vector<std::string>{"alice", "8.5", "14", "7.5", "1", "graded"});
  CHECK(table[2] == std::vector<std::string>{"bob", "0", "3", "0", "", "did not compile"});
  CHECK(table[3] == std::vector<std::string>{"o'brien, \"pat\"\nsecond line", "7.5", "10", "7.5",
                                             "", "graded"});
  CHECK(table[4] ==
        std::vector<std::string>{"carol", "", "", "", "", "error: grading threw: disk full"});
  fs::remove_all(dir);
}

TEST_CASE("csv: the status of a report from grade()", "[report]") {
  CHECK(grading_status(sample_report()) == "graded");
  CHECK(grading_status(build_failed_report()) == "did not compile");
  GradeReport rejected = build_failed_report();
  rejected.tests[0].reason = "rejected failed";
  rejected.build_output = "student/local_ops.cpp defines main, which is not allowed";
  CHECK(grading_status(rejected) == "rejected");
  GradeReport unreadable = build_failed_report();
  unreadable.tests[0].reason = "intake failed";
  CHECK(grading_status(unreadable) == "rejected");
  SECTION("the overload for plain reports uses it") {
    const fs::path dir = scratch_dir("report-csv-plain");
    write_gradebook_csv(std::vector<GradeReport>{sample_report(), rejected}, dir / "g.csv");
    const auto table = parse_csv(read_text(dir / "g.csv"));
    REQUIRE(table.size() == 3);
    CHECK(table[1].back() == "graded");
    CHECK(table[2].back() == "rejected");
    fs::remove_all(dir);
  }
}
