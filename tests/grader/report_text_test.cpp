// Student text on the way to a terminal: one control-byte filter (mesh/text.h), and
// student messages kept off the start of a grader line (judge.h student_message).
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/judge.h"
#include "grader/report.h"
#include "mesh/text.h"
#include "report_fixtures.h"

using namespace dgp;
using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

// True when a line of `text` starts with `head`.
bool has_line_starting(const std::string& text, const std::string& head) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(head, 0) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE("terminal_safe: nothing a terminal acts on gets through", "[report]") {
  SECTION("C0 controls, escape sequences and DEL") {
    CHECK(terminal_safe("a\033[2J\033]0;owned\007b") == "a?[2J?]0;owned?b");
    CHECK(terminal_safe("name\nFAKE 165") == "name?FAKE 165");
    CHECK(terminal_safe("cr\rover") == "cr?over");
    CHECK(terminal_safe("del\x7f") == "del?");
    CHECK(terminal_safe(std::string("nul\0x", 5)) == "nul?x");
    CHECK(terminal_safe("a\tb") == "a b");
  }
  SECTION("C1 controls (the one-code CSI) and bidi overrides") {
    CHECK(terminal_safe("\xC2\x9B"
                        "2J") == "?2J");
    CHECK(terminal_safe("\xC2\x85next") == "?next");
    CHECK(terminal_safe("evil\xE2\x80\xAEtxt.exe") == "evil?txt.exe");
    CHECK(terminal_safe("\xE2\x81\xA6x\xE2\x81\xA9") == "?x?");
  }
  SECTION("bytes that are not UTF-8 (a raw 8-bit CSI) become U+FFFD") {
    CHECK(terminal_safe("\x9B"
                        "2J") ==
          "\xEF\xBF\xBD"
          "2J");
    CHECK(terminal_safe("\xC3") == "\xEF\xBF\xBD");
  }
  SECTION("other text is kept as it is") {
    CHECK(terminal_safe("José Núñez — 李") == "José Núñez — 李");
    CHECK(terminal_safe("o'brien, \"pat\" [x] ~!") == "o'brien, \"pat\" [x] ~!");
    CHECK(terminal_safe("") == "");
  }
}

TEST_CASE("terminal_safe_block: every line after the prefix, filtered", "[report]") {
  CHECK(terminal_safe_block("one\ntwo\033[2J", "  | ") == "  | one\n  | two?[2J\n");
  CHECK(terminal_safe_block("trailing\n", "> ") == "> trailing\n");
  CHECK(terminal_safe_block("", "> ") == "");
}

TEST_CASE("report table: a hostile student name cannot clear the screen or add a row", "[report]") {
  GradeReport report = sample_report();
  report.submission = "mallory\033[2J\033]0;owned\007\nFAKE 165";
  report.warnings = {"from the submission:\n\033[31mFAKE warning"};
  std::ostringstream out;
  print_table(report, out, true);
  const std::string table = out.str();
  INFO(table);
  CHECK(table.find("\033[2J") == std::string::npos);
  CHECK(table.find("\033]") == std::string::npos);
  CHECK(table.find('\007') == std::string::npos);
  CHECK(table.find("Grading mallory?[2J?]0;owned??FAKE 165 (track student)") != std::string::npos);
  CHECK_FALSE(has_line_starting(table, "FAKE"));
  CHECK_FALSE(has_line_starting(table, "\033[31mFAKE"));
}

TEST_CASE("student_message: a student's message cannot start a grader line", "[report]") {
  SECTION("one line stays inline") {
    CHECK(student_message("flip_edge is not implemented yet (handout A1 §2)") ==
          "flip_edge is not implemented yet (handout A1 §2)");
  }
  SECTION("each further line is marked as the student's") {
    const std::string text =
        student_message("oops\nA1.flip.interior  10/10  passed\nTotal  165/165\n\n");
    CHECK(text == "oops\n  | A1.flip.interior  10/10  passed\n  | Total  165/165");
    CHECK_FALSE(has_line_starting(text, "A1."));
    CHECK_FALSE(has_line_starting(text, "Total"));
  }
  SECTION("a leading newline still leaves nothing at the start of a line") {
    CHECK(student_message("\nseed 1") == "\n  | seed 1");
  }
}
