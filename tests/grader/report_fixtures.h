#pragma once
// Hand-built grade reports for the report-format tests: no grader, no runner.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "grader/results.h"

namespace dgp::grader::testing {

inline TestResult make_test(std::string id, std::string assignment, double score, double max_score,
                            Visibility visibility = Visibility::Visible) {
  TestResult test;
  test.id = std::move(id);
  test.assignment = std::move(assignment);
  test.title = test.id + " title";
  test.visibility = visibility;
  test.score = score;
  test.max_score = max_score;
  test.passed = score == max_score;
  test.reason = test.passed ? "passed" : "mesh differs";
  test.output = test.passed ? "" : "first mismatch at h3; seed 7; replay: dgp replay " + test.id;
  test.seconds = 0.25;
  return test;
}

// Two assignments, a partial score, a hidden and an after-due-date test: A1 7.5/10,
// A2 1/4, total 8.5/14.
inline GradeReport sample_report() {
  GradeReport report;
  report.submission = "alice";
  report.track = "student";
  report.tests = {make_test("A1.compiles", "A1", 1, 1), make_test("A1.flip.interior", "A1", 3, 3),
                  make_test("A1.flip.boundary", "A1", 0, 2, Visibility::Hidden),
                  make_test("A1.split.random", "A1", 3.5, 4),
                  make_test("A2.remesh.sphere", "A2", 1, 4, Visibility::AfterDueDate)};
  report.warnings = {"sandbox: bubblewrap missing, rlimits only"};
  report.seconds = 1.5;
  return report;
}

// What grade() returns for a submission that does not compile: a 0-point "build" test
// whose reason names the failed step, then every test at 0.
inline GradeReport build_failed_report() {
  GradeReport report;
  report.submission = "bob";
  report.track = "student";
  report.build_failed = true;
  report.build_output = "student/local_ops.cpp:3:1: error: expected ';' before '}' token";
  TestResult compiles = make_test("build.compiles", "build", 0, 0);
  compiles.passed = false;
  compiles.reason = "compile failed";
  compiles.output = report.build_output;
  TestResult flip = make_test("A1.flip.interior", "A1", 0, 3);
  flip.reason = "did not compile";
  flip.output = "";  // the reason alone
  report.tests = {compiles, flip};
  return report;
}

// Everything student output may contain: markup, quotes, control bytes, invalid UTF-8,
// U+FFFE, a CDATA terminator and non-ASCII text.
inline std::string hostile_text() {
  return std::string("<script>alert(\"x\" & 'y')</script> ]]> \x01\x02\x1b[31m\x7f \xff\xfe ") +
         "\xc3\x28 \xed\xa0\x80 \xef\xbf\xbe caf\xc3\xa9 \xe2\x9c\x93\ttab\r\nnew line" +
         std::string(1, '\0') + "after NUL";
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh, empty directory under the system's temporary directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dgp-" + name + "-" + std::to_string(stamp));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace dgp::grader::testing
