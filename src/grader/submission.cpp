// build_submission(): intake, compile, symbol check, link; the first failing step ends it
// with a SubmissionBuild that says which step and why.
#include <cstdlib>
#include <filesystem>

#include "grader/submission_internal.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

SubmissionBuild& failed(SubmissionBuild& build, const char* step, std::string message) {
  build.ok = false;
  build.failed_step = step;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  build.message = std::move(message);
  return build;
}

SubmissionBuild build_in(const fs::path& submission, const fs::path& work_dir) {
  const auto& config = detail::submission_config();
  SubmissionBuild build;
  const fs::path build_dir = work_dir / "build";
  fs::create_directories(build_dir);
  if (auto failure = detail::take_files(submission, work_dir, build_dir, config.manifest, build);
      !failure.empty()) {
    return failed(build, "intake", failure);
  }
  for (const auto& name : build.taken_files) {
    bool refused = false;
    if (auto errors = detail::compile_file(config, build_dir, name, build.taken_files, refused);
        !errors.empty()) {
      return failed(build, refused ? "rejected" : "compile", errors);
    }
  }
  std::string offences;
  for (const auto& name : build.taken_files)
    offences += detail::check_object(config, build_dir, name);
  if (!offences.empty()) return failed(build, "rejected", offences);
  if (auto errors = detail::link_runner(config, build_dir, build); !errors.empty()) {
    return failed(build, "link", errors);
  }
  build.ok = true;
  build.runner = build_dir / "dgp-runner";
  if (!config.reference_local_ops_objects.empty())
    build.reference_ops_runner = build_dir / "dgp-runner-reference-ops";
  return build;
}

}  // namespace

const std::vector<std::string>& submission_manifest() {
  return detail::submission_config().manifest;
}

SubmissionBuild build_submission(const fs::path& submission, const fs::path& work_dir) {
  std::error_code error;
  fs::create_directories(work_dir, error);
  if (error || !fs::is_directory(work_dir)) {
    throw IOError(work_dir.string(), "",
                  "build_submission: cannot create the work directory" +
                      (error ? " (" + error.message() + ")" : std::string()));
  }
  try {
    return build_in(fs::absolute(submission), fs::absolute(work_dir));
  } catch (const fs::filesystem_error& e) {
    SubmissionBuild build;
    return failed(build, "intake", std::string("unreadable submission (") + e.what() + ")");
  }
}

}  // namespace dgp::grader
