// dgp grade [--track T] [--submission PATH] [--results-json FILE] [--junit FILE] [--list]
//           [--only PATTERN] [--runner EXE] [--regenerate-expected] [--expected-files]:
// grades this build's student track (or a submission, or the reference) on the catalog of
// graded tests and prints the table and the feedback of every failing test. Exit 0 when
// grading ran, whatever the score; 2 when it could not run.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/grade.h"
#include "grader/report.h"
#include "mesh/text.h"

namespace dgp::cli {
namespace {

struct GradeArgs {
  std::string track = "student";
  std::string submission;
  std::string results_json;
  std::string junit;
  std::string only;
  std::string runner;
  std::string work_dir;
  bool list = false;
  bool regenerate = false;
  bool expected_files = false;
  int threads = 2;
};

int list_tests(const GradeArgs& args) {
  const std::vector<grader::TestCase> tests = grader::select_tests(args.only);
  for (const grader::TestCase& test : tests) {
    std::cout << test.id << "  " << test.points << " pt  " << grader::to_string(test.visibility)
              << "  " << grader::to_string(test.kind) << "  " << test.timeout_seconds << " s  "
              << test.title
              << (test.local_ops_track.empty()
                      ? ""
                      : "  [on the " + test.local_ops_track + "'s local operations]")
              << '\n';
  }
  for (const grader::AssignmentPoints& total : grader::points_per_assignment(tests)) {
    std::cout << total.assignment << (total.extra_credit ? " (extra credit)" : "") << ": "
              << total.points << " points in " << total.tests << " tests\n";
  }
  if (!grader::has_hidden_tests()) {
    std::cout << "(this tree has the visible tests only; hidden tests run in the autograder)\n";
  }
  return kSuccess;
}

int regenerate(const GradeArgs& args) {
  const auto written = grader::regenerate_expected(grader::default_expected_dir(), args.only);
  std::cout << "wrote the expected results of " << written.size() << " visible tests to "
            << grader::default_expected_dir().string() << '\n';
  return kSuccess;
}

// Each failing test's feedback, indented under its id: the judge has already put any
// student text (messages, runner output) on lines of its own after "| ".
void print_feedback(const grader::GradeReport& report) {
  for (const grader::TestResult& test : report.tests) {
    if (test.passed || test.output.empty()) continue;
    std::cout << "\n"
              << test.id << ": " << terminal_safe(test.reason) << "\n"
              << terminal_safe_block(test.output, "  ");
  }
}

int run_grade(const GradeArgs& args) {
  if (args.list) return list_tests(args);
  if (args.regenerate) return regenerate(args);
  grader::GradeOptions options;
  options.track = args.track;
  if (!args.submission.empty()) options.submission = args.submission;
  if (!args.runner.empty()) options.runner = args.runner;
  options.only = args.only;
  options.work_dir = args.work_dir;
  options.expected_from_files = args.expected_files;
  options.threads = std::size_t(std::max(1, args.threads));
  const grader::GradeReport report = grader::grade(options);
  grader::print_table(report, std::cout, isatty(STDOUT_FILENO) != 0);
  print_feedback(report);
  if (!args.results_json.empty()) grader::write_results_json(report, args.results_json);
  if (!args.junit.empty()) grader::write_junit(report, args.junit);
  return kSuccess;
}

}  // namespace

Command add_grade_command(CLI::App& app) {
  auto args = std::make_shared<GradeArgs>();
  CLI::App* sub =
      app.add_subcommand("grade", "Grade the assignment functions on the catalog of graded tests.");
  sub->add_option("--track", args->track,
                  "whose functions to grade: student (default) or reference")
      ->check(CLI::IsMember({"student", "reference"}));
  sub->add_option("--submission", args->submission,
                  "a submission folder or .zip to build and grade");
  sub->add_option("--results-json", args->results_json,
                  "also write Gradescope's results.json here");
  sub->add_option("--junit", args->junit, "also write JUnit XML here");
  sub->add_flag("--list", args->list,
                "list the tests (id, points, visibility, kind, timeout) and totals");
  sub->add_option("--only", args->only,
                  "grade only the tests whose id matches this glob, e.g. 'A1.flip.*'");
  sub->add_option("--runner", args->runner, "use this prebuilt runner executable (for tests)");
  sub->add_option("--work-dir", args->work_dir, "keep each test's task, input and result here");
  sub->add_option("-j,--jobs", args->threads, "tests graded at once (default 2)");
  sub->add_flag("--regenerate-expected", args->regenerate,
                "instructor: write the visible tests' expected results to tests/expected");
  sub->add_flag(
      "--expected-files", args->expected_files,
      "judge against tests/expected even when the reference is linked (as the student tree does)");
  sub->footer(
      "Each failing test prints what differs, its seed and a replay command (dgp replay TEST-ID).\n"
      "Exit status: 0 when grading ran, whatever the score; 2 when it could not run (no runner,\n"
      "a bad option, a missing or corrupt expected-results file).");
  return {sub, [args] { return run_guarded("dgp grade", [&] { return run_grade(*args); }); }};
}

}  // namespace dgp::cli
