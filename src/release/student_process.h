#pragma once
// Running the tools a release needs (git, tar, ./lab, dgp) and temporary folders.

#include <filesystem>
#include <string>
#include <vector>

namespace dgp::release {

struct ProcessResult {
  int exit_code = -1;  // -1: killed by a signal or not run
  std::string output;  // stdout and stderr, merged
};

// Runs argv in `cwd` through the shell (each argument quoted) and returns its merged output.
// `log`, if not empty, receives the output instead (output stays empty). \throw Error when
// the shell cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::filesystem::path& log = {});

// A fresh folder under the system's temporary directory, removed with its content by the
// destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace dgp::release
