// dgp grade-all DIR [-j N] [--csv FILE] [--out DIR] [--track T] [--only GLOB]: grades every
// submission in DIR (each a subfolder or a .zip) in parallel, shows progress on stderr and
// prints one line per student. Exit 0 when the batch ran (whatever the submissions did),
// 2 for a missing DIR, an unwritable output or bad options.

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "grader/grade_all.h"
#include "mesh/text.h"

namespace dgp::cli {
namespace {

struct GradeAllArgs {
  std::string dir;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::string csv;
  std::string out;
  std::string work;
  std::string track = "student";
  std::string only;
};

std::string row_summary(const grader::GradebookRow& row) {
  const bool is_error = row.status.rfind("error", 0) == 0;
  const std::string points = is_error ? "-"
                                      : grader::format_points(row.report.score()) + "/" +
                                            grader::format_points(row.report.max_score());
  return terminal_safe(row.report.submission) + ": " + points + " (" + terminal_safe(row.status) +
         ")";
}

// A bar redrawn in place on a terminal; one line per finished submission otherwise (a log).
void show_progress(const grader::GradebookRow& row, std::size_t done, std::size_t total,
                   bool is_terminal) {
  if (!is_terminal) {
    std::cerr << "grade-all: [" << done << "/" << total << "] " << row_summary(row) << '\n';
    return;
  }
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
  const std::string name = terminal_safe(row.report.submission.substr(0, 30));
  std::cerr << "\r\033[K[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
            << done << "/" << total << "  " << name << std::flush;
  if (done == total) std::cerr << '\n';
}

// Names and statuses are student text (folder names, exception messages): filtered.
void print_summary(const std::vector<grader::GradebookRow>& rows) {
  std::size_t width = 7;
  for (const auto& row : rows) width = std::max(width, terminal_safe(row.report.submission).size());
  std::cout << std::left << std::setw(int(width)) << "STUDENT"
            << "  POINTS    STATUS\n";
  for (const auto& row : rows) {
    const bool is_error = row.status.rfind("error", 0) == 0;
    const std::string points = is_error ? "-"
                                        : grader::format_points(row.report.score()) + "/" +
                                              grader::format_points(row.report.max_score());
    std::cout << std::setw(int(width)) << terminal_safe(row.report.submission) << "  "
              << std::setw(8) << points << "  " << terminal_safe(row.status) << '\n';
  }
  std::cout << std::right << rows.size() << (rows.size() == 1 ? " submission" : " submissions")
            << " graded\n";
}

// A gradebook that cannot be written should be known before the batch, not after it.
void check_output_folder(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw IOError(file, "", "cannot write the gradebook (no folder " + parent.string() + ")");
}

int run_grade_all(const GradeAllArgs& args) {
  if (!args.csv.empty()) check_output_folder(args.csv);
  grader::BatchOptions options;
  options.submissions_dir = args.dir;
  options.jobs = args.jobs;
  options.track = args.track;
  options.only = args.only;
  options.work_dir = args.work;
  if (!args.out.empty()) options.out_dir = args.out;
  const bool is_terminal = ::isatty(STDERR_FILENO) == 1;
  // An empty bar at once: the first submission may take a while to build and grade.
  if (is_terminal) {
    const std::size_t total = grader::list_submissions(args.dir).size();
    if (total > 0) show_progress(grader::GradebookRow{}, 0, total, true);
  }
  options.on_done = [is_terminal](const grader::GradebookRow& row, std::size_t done,
                                  std::size_t total) {
    show_progress(row, done, total, is_terminal);
  };
  const std::vector<grader::GradebookRow> rows = grader::grade_all(options);
  if (!args.csv.empty()) grader::write_gradebook_csv(rows, args.csv);
  print_summary(rows);
  return kSuccess;
}

}  // namespace

Command add_grade_all_command(CLI::App& app) {
  auto args = std::make_shared<GradeAllArgs>();
  CLI::App* sub = app.add_subcommand(
      "grade-all", "Grade a folder of submissions (subfolders or .zip files) into a gradebook.");
  sub->add_option("DIR", args->dir, "folder holding one subfolder or .zip per student")->required();
  sub->add_option("-j,--jobs", args->jobs, "submissions graded at the same time")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--csv", args->csv, "write the gradebook here (one row per student)");
  sub->add_option("--out", args->out, "write each student's results.json to OUT/STUDENT/");
  sub->add_option("--work", args->work, "scratch folder (default: a temporary one, removed)");
  sub->add_option("--track", args->track, "whose functions the runners call")
      ->check(CLI::IsMember({"student", "reference"}))
      ->capture_default_str();
  sub->add_option("--only", args->only, "grade only the tests whose id matches this glob");
  sub->footer(
      "Gradebook columns: student, total, max, one per assignment, status (graded, did not\n"
      "compile, rejected, or error: ...). A submission whose grading fails becomes an error\n"
      "row; the batch goes on.\n"
      "Exit status: 0 the batch ran; 2 bad input or usage (no such DIR, unwritable CSV).");
  return {sub, [args] { return run_guarded(args->dir, [&] { return run_grade_all(*args); }); }};
}

}  // namespace dgp::cli
