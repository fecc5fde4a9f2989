#include "grader/launch.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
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
  const auto end =
      at == std::string::npos ? at : output.find('`', at + std::strlen(kRefusedSyscallPhrase));
  if (exit_code != kRefusedSyscallExit || end == std::string::npos) return describe;
  return output.substr(at, end + 1 - at);
}

#ifndef DGP_HAVE_SANDBOX
// Reads the result pipe until it closes, the deadline passes or the limit is exceeded.
void read_result_pipe(int fd, Launch& launch, std::size_t limit,
                      std::chrono::steady_clock::time_point deadline) {
  char buffer[65536];
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now())
            .count();
    pollfd entry{fd, POLLIN, 0};
    if (left <= 0 || poll(&entry, 1, static_cast<int>(left)) <= 0) return;
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    launch.result.append(buffer, static_cast<std::size_t>(n));
    if (launch.result.size() > limit) {
      launch.result_too_large = true;
      return;
    }
  }
}

// Without the sandbox library: fork/exec in the folder itself, the result pipe read until
// the deadline, then a kill.
Launch fork_exec(const std::filesystem::path& runner, const std::filesystem::path& folder,
                 double timeout_seconds, std::size_t result_bytes) {
  const auto start = std::chrono::steady_clock::now();
  Launch launch;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error("launch_runner: no pipe");
  const pid_t pid = fork();
  if (pid < 0) throw Error("launch_runner: fork failed");
  if (pid == 0) {
    if (dup2(fds[1], 3) < 0 || chdir(folder.c_str()) != 0) _exit(126);
    execl(runner.c_str(), runner.c_str(), ".", "--result-fd", "3", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(timeout_seconds));
  read_result_pipe(fds[0], launch, result_bytes, deadline);
  close(fds[0]);
  int status = 0;
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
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
                     double timeout_seconds, std::size_t result_bytes) {
  if (!std::filesystem::is_regular_file(runner))
    throw InvalidInput("launch_runner: no runner executable at " + runner.string());
  if (!std::filesystem::is_directory(folder))
    throw InvalidInput("launch_runner: no task folder " + folder.string());
#ifdef DGP_HAVE_SANDBOX
  SandboxSpec spec;
  spec.argv = {std::filesystem::absolute(runner).string(), ".", "--result-fd",
               std::to_string(kResultFd)};
  spec.work_dir = std::filesystem::absolute(folder);
  spec.private_folder = true;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file()) spec.inputs.push_back(entry.path().filename().string());
  }
  std::sort(spec.inputs.begin(), spec.inputs.end());
  spec.result_bytes = result_bytes;
  spec.limits.cpu_seconds = timeout_seconds;
  spec.limits.wall_seconds = timeout_seconds * 1.5 + 1;
  // The inputs are kilobytes and a result is sent, not written: a few files' room.
  spec.limits.disk_bytes = std::size_t{64} << 20;
  const SandboxOutcome outcome = run_sandboxed(spec);
  Launch launch;
  launch.exited_cleanly = outcome.exited_cleanly();
  launch.describe = refusal_or(outcome.exit_code, outcome.output, outcome.describe());
  launch.output = outcome.output;
  launch.result = outcome.result;
  launch.result_too_large = outcome.result_too_large;
  launch.seconds = outcome.wall_seconds;
  launch.cpu_seconds = outcome.cpu_seconds;
  return launch;
#else
  return fork_exec(runner, folder, timeout_seconds, result_bytes);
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
