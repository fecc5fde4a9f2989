// Launching one command and waiting for it: its output is drained while it runs (so it
// never blocks on a full pipe), the wall clock is watched, and on the way out everything
// it started is killed and reaped.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "grader/sandbox_internal.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The sandbox uid must own the work dir (its only writable place) and pass through the
// private temporary directories above it (mkdtemp makes them 0700).
void open_work_dir(const fs::path& work_dir, int uid) {
  if (uid < 0) return;
  std::error_code error;
  const auto id = static_cast<uid_t>(uid);
  [[maybe_unused]] int ignored = chown(work_dir.c_str(), id, id);
  for (auto it = fs::recursive_directory_iterator(work_dir, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    // Never a file with other names: a hard link could make us chown a file elsewhere.
    struct stat info {};
    if (lstat(it->path().c_str(), &info) != 0 || (S_ISREG(info.st_mode) && info.st_nlink > 1)) {
      continue;
    }
    ignored = lchown(it->path().c_str(), id, id);
  }
  const auto temp = fs::weakly_canonical(fs::temp_directory_path(error), error);
  for (auto dir = fs::weakly_canonical(work_dir, error).parent_path();
       dir.string().size() > temp.string().size() && dir.string().rfind(temp.string(), 0) == 0;
       dir = dir.parent_path()) {
    struct stat info {};
    if (stat(dir.c_str(), &info) == 0 && info.st_uid == geteuid() && !(info.st_mode & S_IXOTH)) {
      ignored = chmod(dir.c_str(), (info.st_mode & 07777) | S_IXOTH);
    }
  }
}

// The output pipe: up to the cap is kept, the rest read and dropped.
struct Drain {
  int fd = -1;
  std::string* output = nullptr;
  std::size_t cap = 0;
  bool truncated = false;

  void read_some() {
    char buffer[65536];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    if (n <= 0) {
      close(fd);
      fd = -1;
      return;
    }
    const auto size = static_cast<std::size_t>(n);
    const std::size_t room = cap - std::min(cap, output->size());
    output->append(buffer, std::min(room, size));
    if (size > room) truncated = true;
  }
};

// The process group, and (when a uid was dropped to) every process of the sandbox uid:
// one in a new session escaped the group. A pid namespace dies with its first process,
// so there the uid sweep is needed only when the command was killed.
void kill_tree(pid_t pid, int uid, bool sweep) {
  kill(-pid, SIGKILL);
  kill(pid, SIGKILL);
  if (sweep) detail::kill_uid(uid);
}

// Fills in how it ended. The wrappers report a signal as 128 + its number; unshare
// re-raises it.
void record_status(SandboxOutcome& outcome, int status, const rusage& usage) {
  if (WIFEXITED(status)) {
    outcome.exit_code = WEXITSTATUS(status);
    if (outcome.method != SandboxMethod::RlimitsOnly && outcome.exit_code > 128 &&
        outcome.exit_code < 128 + 32) {
      outcome.signal = outcome.exit_code - 128;
      outcome.exit_code = -1;
    }
  } else if (WIFSIGNALED(status)) {
    outcome.signal = WTERMSIG(status);
  }
  const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  outcome.cpu_seconds = cpu;
  outcome.cpu_exceeded =
      outcome.signal == SIGXCPU ||
      (outcome.signal == SIGKILL && !outcome.timed_out && cpu >= outcome.limits.cpu_seconds - 0.05);
  if (outcome.timed_out) outcome.exit_code = -1;
}

}  // namespace

namespace {

struct Watch {
  pid_t pid;
  int pidfd;
  int uid;
  bool pid_namespace;
  Drain drain;
  Clock::time_point deadline;
};

// Waits for the child and the end of its output, killing the tree at the deadline; after
// the child ended, whatever still holds the pipe (an escaped background process) is killed.
void watch(Watch& w, SandboxOutcome& outcome) {
  int status = 0;
  rusage usage{};
  bool reaped = false;
  while (!reaped || w.drain.fd >= 0) {
    const auto now = Clock::now();
    if (now >= w.deadline) {
      if (!reaped && !outcome.timed_out) {
        outcome.timed_out = true;
        kill_tree(w.pid, w.uid, true);
        w.deadline = now + std::chrono::seconds(2);  // for the output still in the pipe
      } else if (w.drain.fd >= 0) {
        close(w.drain.fd);  // it ended or was killed, yet the pipe stays open: give up
        w.drain.fd = -1;
        continue;
      } else {
        break;  // killed but not gone yet: the blocking wait below
      }
    }
    pollfd fds[2] = {{w.drain.fd, POLLIN, 0}, {reaped ? -1 : w.pidfd, POLLIN, 0}};
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(w.deadline - now).count();
    const long long most = w.pidfd < 0 ? 10 : 1000;  // no pidfd: poll for the exit
    if (poll(fds, 2, static_cast<int>(std::clamp<long long>(left, 1, most))) < 0 &&
        errno != EINTR) {
      break;
    }
    if (fds[0].revents != 0) w.drain.read_some();
    if (!reaped && (fds[1].revents != 0 || w.pidfd < 0)) {
      // Anything it left behind is killed while its zombie still holds the pid (and so the
      // group id): after the wait, both could name somebody else.
      if (w.pidfd >= 0) kill_tree(w.pid, w.uid, !w.pid_namespace);
      const pid_t done = wait4(w.pid, &status, WNOHANG, &usage);
      if (done == w.pid) {
        reaped = true;
        if (w.pidfd < 0) kill_tree(w.pid, w.uid, !w.pid_namespace);
        w.deadline = std::min(w.deadline, Clock::now() + std::chrono::seconds(1));
      }
    }
  }
  if (!reaped) {
    kill_tree(w.pid, w.uid, true);
    wait4(w.pid, &status, 0, &usage);
  }
  if (w.drain.fd >= 0) close(w.drain.fd);
  record_status(outcome, status, usage);
}

void check_spec(const SandboxSpec& spec) {
  if (spec.argv.empty() || spec.argv.front().empty() || spec.argv.front().front() != '/') {
    throw InvalidInput("run_sandboxed: argv must start with an absolute path");
  }
  std::error_code error;
  if (!fs::is_directory(spec.work_dir, error)) {
    throw InvalidInput("run_sandboxed: work_dir does not exist (" + spec.work_dir.string() + ")");
  }
}

}  // namespace

SandboxOutcome run_sandboxed(const SandboxSpec& spec, SandboxMethod method) {
  check_spec(spec);
  SandboxOutcome outcome;
  outcome.method = method;
  outcome.limits = spec.limits;
  SandboxSpec absolute = spec;
  absolute.work_dir = fs::absolute(spec.work_dir);
  const detail::UidSlot slot;
  open_work_dir(absolute.work_dir, slot.uid());
  const auto plan = detail::make_plan(method, absolute, slot.uid());
  const auto start = Clock::now();
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    outcome.output = std::string("sandbox: no pipe (") + std::strerror(errno) + ")";
    return outcome;
  }
  const pid_t pid = detail::spawn_child(plan, pipe_fds[1]);
  close(pipe_fds[1]);
  if (pid < 0) {
    close(pipe_fds[0]);
    outcome.output = std::string("sandbox: cannot fork (") + std::strerror(errno) + ")";
    return outcome;
  }
  fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  const auto wall = std::chrono::duration<double>(std::max(spec.limits.wall_seconds, 0.01));
  Watch w{pid,
          pidfd,
          slot.uid(),
          method != SandboxMethod::RlimitsOnly,
          Drain{pipe_fds[0], &outcome.output, spec.limits.output_bytes, false},
          start + std::chrono::duration_cast<Clock::duration>(wall)};
  watch(w, outcome);
  if (pidfd >= 0) close(pidfd);
  outcome.output_truncated = w.drain.truncated;
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

}  // namespace dgp::grader
