#pragma once
// Launching the untrusted runner on one task folder: in the sandbox (sandbox.h) when this
// build has it, else a plain fork/exec with a wall-clock kill (a fallback, with a warning).
// The runner gets a private copy of the folder's files; its result comes back over a pipe
// (never as a file of the folder), read within the same deadline and up to a size limit.

#include <cstddef>
#include <filesystem>
#include <string>

namespace dgp::grader {

struct Launch {
  bool exited_cleanly = false;
  std::string describe;  // the sandbox's phrase: "killed by SIGSEGV (segmentation fault)", ...
  std::string output;    // what the runner printed (never a verdict; shown as a hint only)
  std::string result;    // the result bundle it sent (protocol.h), at most the limit
  bool result_too_large = false;  // it sent more than the limit: refused whole
  double seconds = 0;
  // The runner's CPU time, measured from outside (wait4's rusage); 0 without the sandbox.
  double cpu_seconds = 0;
};

// Runs `runner . --result-fd 3` on a private copy of FOLDER's files (the judge's inputs),
// reading at most `result_bytes` of result. Never throws for anything the runner does;
// \throw InvalidInput when the runner or folder does not exist.
Launch launch_runner(const std::filesystem::path& runner, const std::filesystem::path& folder,
                     double timeout_seconds, std::size_t result_bytes);

// "" or why the runner is not isolated as well as it could be (for GradeReport::warnings).
std::string launch_warning();

}  // namespace dgp::grader
