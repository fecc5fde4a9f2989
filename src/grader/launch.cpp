#include "grader/launch.h"

#include <chrono>
#include <csignal>
#include <cstring>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "grader/runner_filter.h"
#include "mesh/errors.h"
#ifdef DGP_HAVE_SANDBOX
#include "grader/sandbox.h"
#endif

namespace dgp::grader {
namespace {

// "the sandbox refused system call `execve`" when the runner's seccomp filter stopped it
// (runner_filter.h), else `describe`.
std::string refusal_or(int exit_code, const std::string& output, const std::string& describe) {
  const auto at = output.find(kRefusedSyscallPhrase);
  const auto end = at == std::string::npos ? at : output.find('`', at + std::strlen(kRefusedSyscallPhrase));
  if (exit_code != kRefusedSyscallExit || end == std::string::npos) return describe;
  return output.substr(at, end + 1 - at);
}

#ifndef DGP_HAVE_SANDBOX
// Without the sandbox library: fork/exec, poll for the exit, kill at the deadline.
Launch fork_exec(const std::filesystem::path& runner, const std::filesystem::path& folder,
                 double timeout_seconds) {
  const auto start = std::chrono::steady_clock::now();
  Launch launch;
  const pid_t pid = fork();
  if (pid < 0) throw Error("launch_runner: fork failed");
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(126);
    execl(runner.c_str(), runner.c_str(), ".", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > timeout_seconds) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      launch.describe =
          "timed out after " + std::to_string(int(timeout_seconds)) + " s (wall clock)";
      return launch;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  launch.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFSIGNALED(status)) {
    launch.describe = "killed by signal " + std::to_string(WTERMSIG(status));
  } else {
    launch.exited_cleanly = WEXITSTATUS(status) == 0;
    launch.describe = refusal_or(WEXITSTATUS(status), launch.output,
                                 "exited with code " + std::to_string(WEXITSTATUS(status)));
  }
  return launch;
}
#endif

}  // namespace

Launch launch_runner(const std::filesystem::path& runner, const std::filesystem::path& folder,
                     double timeout_seconds) {
  if (!std::filesystem::is_regular_file(runner))
    throw InvalidInput("launch_runner: no runner executable at " + runner.string());
  if (!std::filesystem::is_directory(folder))
    throw InvalidInput("launch_runner: no task folder " + folder.string());
#ifdef DGP_HAVE_SANDBOX
  SandboxSpec spec;
  // The runner is started in its work folder and told "." rather than the absolute path:
  // inside bubblewrap the folders above the work folder may not be searchable.
  spec.argv = {std::filesystem::absolute(runner).string(), "."};
  spec.work_dir = std::filesystem::absolute(folder);
  spec.read_only = {std::filesystem::absolute(runner)};
  spec.limits.cpu_seconds = timeout_seconds;
  spec.limits.wall_seconds = timeout_seconds * 1.5 + 1;
  const SandboxOutcome outcome = run_sandboxed(spec);
  return {outcome.exited_cleanly(), refusal_or(outcome.exit_code, outcome.output, outcome.describe()),
          outcome.output, outcome.wall_seconds, outcome.cpu_seconds};
#else
  return fork_exec(runner, folder, timeout_seconds);
#endif
}

std::string launch_warning() {
#ifdef DGP_HAVE_SANDBOX
  return sandbox_warning();
#else
  return "sandbox: not built into this program; the runner ran unisolated (fork/exec)";
#endif
}

}  // namespace dgp::grader
