// dgp release student|autograder: the instructor's two releases (src/release/). Exit 0
// done, 1 a check of the release failed (a leak, a failed build), 2 bad input or usage.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "release/autograder.h"

namespace dgp::cli {
namespace {

struct ReleaseAutograderArgs {
  std::string out;
  bool force = false;
};

int run_release_autograder(const ReleaseAutograderArgs& args) {
  release::AutograderOptions options;
  options.out = args.out;
  options.force = args.force;
  release::write_autograder_bundle(options);
  return kSuccess;
}

void add_release_autograder(CLI::App& release, std::vector<std::function<int()>>& runs) {
  auto args = std::make_shared<ReleaseAutograderArgs>();
  CLI::App* sub = release.add_subcommand(
      "autograder", "Write the Gradescope bundle: setup.sh, run_autograder, hidden tests.");
  sub->add_option("--out", args->out, "the bundle to write (FILE.zip)")->required();
  sub->add_flag("--force", args->force, "replace an existing FILE.zip");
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
  add_release_autograder(*sub, *runs);
  return {sub, [runs] {
            for (const auto& run : *runs) {
              if (const int code = run(); code >= 0) return code;
            }
            return static_cast<int>(kBadInput);
          }};
}

}  // namespace dgp::cli
