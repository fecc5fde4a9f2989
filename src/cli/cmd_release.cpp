// dgp release student|autograder: the instructor's two releases (src/release/). Exit 0
// done, 1 a check of the release failed (a leak, a failed build), 2 bad input or usage.

#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "release/autograder.h"
#include "release/student.h"

namespace dgp::cli {
namespace {

struct ReleaseStudentArgs {
  release::StudentReleaseOptions options;
  std::vector<std::string> assignments;
};

int run_release_student(ReleaseStudentArgs& args) {
  args.options.assignments = args.assignments;
  args.options.grader = std::filesystem::read_symlink("/proc/self/exe");
  const release::ReleaseSource source = release::instructor_source(release::instructor_tree());
  return release::make_student_release(source, args.options, std::cout);
}

void add_release_student(CLI::App& release, std::vector<std::function<int()>>& runs) {
  auto args = std::make_shared<ReleaseStudentArgs>();
  CLI::App* sub = release.add_subcommand(
      "student", "Write the students' starter tree from the last commit, then check it.");
  sub->add_option("--out", args->options.out, "the folder to write (new or empty)")->required();
  sub->add_option("--assignments", args->assignments,
                  "the parts to release, e.g. A1,A6 (default: all)")
      ->delimiter(',');
  const std::map<std::string, release::OthersMode> modes = {
      {"absent", release::OthersMode::Absent}, {"present", release::OthersMode::Present}};
  sub->add_option("--others,--stubs-of-others", args->options.others,
                  "the parts not chosen: absent (no handout, no scenes; their stub file stays, "
                  "the framework needs it) or present (default absent)")
      ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case));
  sub->add_flag("--force", args->options.force,
                "replace the content of a non-empty folder; release the last commit even when "
                "reference/ has uncommitted changes (warned)");
  sub->add_flag("--skip-build", args->options.skip_build,
                "check the files only: no build of the copy (leaks, README, a graded stub run)");
  sub->add_flag("--full-check", args->options.full_check,
                "also run ./lab test in the copy (a second full build)");
  sub->footer(
      "Checks, in a scratch copy: no file, function body or symbol of reference/, no hidden\n"
      "test id, a README for students; the stubs grade at 0; ./lab configures, builds and\n"
      "grades (unless --skip-build). Exit status: 0 released and checked, 1 a check failed\n"
      "(each failure names its file), 2 bad input: a non-empty --out without --force, an\n"
      "unknown assignment, or uncommitted changes to reference/ without --force (the release\n"
      "is made from the last commit: with --force it goes on without them, and says so).");
  runs.push_back([sub, args] {
    if (!sub->parsed()) return -1;
    return run_guarded("release student", [&] { return run_release_student(*args); });
  });
}

struct ReleaseAutograderArgs {
  std::string out;
  bool force = false;
};

int run_release_autograder(const ReleaseAutograderArgs& args) {
  release::AutograderOptions options;
  options.out = args.out;
  options.force = args.force;
  release::write_autograder_bundle(options, std::cout);
  return kSuccess;
}

void add_release_autograder(CLI::App& release, std::vector<std::function<int()>>& runs) {
  auto args = std::make_shared<ReleaseAutograderArgs>();
  CLI::App* sub = release.add_subcommand(
      "autograder",
      "Write the Gradescope bundle from the last commit: setup.sh, run_autograder, hidden tests.");
  sub->add_option("--out", args->out, "the bundle to write (FILE.zip)")->required();
  sub->add_flag("--force", args->force,
                "replace an existing FILE.zip; bundle the last commit even when reference/ has "
                "uncommitted changes (warned)");
  sub->footer(
      "The bundle holds the last commit's framework, stubs, reference and hidden tests (never\n"
      "uncommitted edits). Exit status: 0 written, 2 bad input: --out not a .zip, an existing\n"
      "FILE.zip without --force, or uncommitted changes to reference/ without --force.");
  runs.push_back([sub, args] {
    if (!sub->parsed()) return -1;
    return run_guarded(args->out, [&] { return run_release_autograder(*args); });
  });
}

}  // namespace

Command add_release_command(CLI::App& app) {
  CLI::App* sub =
      app.add_subcommand("release", "Make the student starter tree or the Gradescope bundle.");
  sub->require_subcommand(1);
  auto runs = std::make_shared<std::vector<std::function<int()>>>();
  add_release_student(*sub, *runs);
  add_release_autograder(*sub, *runs);
  return {sub, [runs] {
            for (const auto& run : *runs) {
              if (const int code = run(); code >= 0) return code;
            }
            return static_cast<int>(kBadInput);
          }};
}

}  // namespace dgp::cli
