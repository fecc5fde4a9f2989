// Launching one command and waiting for it: its output is drained while it runs (so it
// never blocks on a full pipe), the wall clock is watched, and on the way out everything
// it started is killed and reaped.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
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

// A pipe from the command: up to the cap is kept; beyond it the output is read and dropped,
// while the result pipe is closed (a result that large is refused whole).
struct Drain {
  int fd = -1;
  std::string* output = nullptr;
  std::size_t cap = 0;
  bool close_when_full = false;
  bool truncated = false;

  void stop() {
    if (fd >= 0) close(fd);
    fd = -1;
  }
  void read_some() {
    char buffer[65536];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    if (n <= 0) return stop();
    const auto size = static_cast<std::size_t>(n);
    const std::size_t room = cap - std::min(cap, output->size());
    output->append(buffer, std::min(room, size));
    if (size > room) {
      truncated = true;
      if (close_when_full) stop();
    }
  }
};

// A folder of ours in the temporary directory (0711: the sandbox uid may pass through it,
// not list it), removed with its contents at the end of the launch.
class Staging {
 public:
  explicit Staging(const char* prefix) {
    std::error_code error;
    std::string pattern = (fs::temp_directory_path(error) / prefix).string() + "-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) return;
    path_ = pattern;
    chmod(path_.c_str(), 0711);
  }
  ~Staging() {
    std::error_code error;
    if (!path_.empty()) fs::remove_all(path_, error);
  }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Whether any uid may run `program`: every folder above it searchable by others, and the
// file readable and executable by them (a checkout in a 0700 folder is not).
bool others_can_run(const fs::path& program) {
  struct stat info {};
  if (stat(program.c_str(), &info) != 0 ||
      (info.st_mode & (S_IROTH | S_IXOTH)) != (S_IROTH | S_IXOTH))
    return false;
  for (auto dir = program.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (stat(dir.c_str(), &info) != 0 || !(info.st_mode & S_IXOTH)) return false;
    if (dir == dir.root_path()) break;
  }
  return true;
}

// A copy of `from` at `to`, readable and executable by all. False when it cannot be made.
bool copy_program(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::create_directories(to.parent_path(), error);
  if (error || !fs::copy_file(from, to, fs::copy_options::overwrite_existing, error)) return false;
  fs::permissions(to, fs::perms(0755), error);
  return !error;
}

// Everything a launch prepares beyond the plan: the descriptors to pass (at kResultFd + k),
// the folders staged for it, and why it cannot start ("" when it can).
struct Prepared {
  std::vector<int> passed;
  std::unique_ptr<Staging> program_copy;  // argv[0] where the sandbox uid can reach it
  std::unique_ptr<Staging> host_folder;   // rlimits' stand-in for a private folder
  detail::PlanExtras extras;
  std::string failure;

  Prepared() = default;
  Prepared(const Prepared&) = delete;
  Prepared& operator=(const Prepared&) = delete;
  ~Prepared() {
    for (int fd : passed) {
      if (fd >= 0) close(fd);
    }
  }
  // The program is the caller's (it may be a link, as /bin/sh is); an input never is.
  int open_passed(const fs::path& path, const char* what, bool follow = false) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | (follow ? 0 : O_NOFOLLOW));
    if (fd < 0 && failure.empty())
      failure = std::string("sandbox: cannot open ") + what + " " + path.string() + " (" +
                std::strerror(errno) + ")";
    passed.push_back(fd);
    return fd;
  }
};

// A private folder under bubblewrap or unshare: the program and the inputs as descriptors.
void pass_private_files(const SandboxSpec& spec, Prepared& prepared) {
  const int program = prepared.open_passed(spec.argv.front(), "the program", true);
  struct stat info {};
  if (program >= 0 && fstat(program, &info) == 0)
    prepared.extras.program_bytes = static_cast<std::size_t>(info.st_size);
  for (const auto& name : spec.inputs) prepared.open_passed(spec.work_dir / name, "the input");
}

// A private folder under rlimits: a fresh host folder holding copies of the program and inputs.
void stage_private_folder(const SandboxSpec& spec, int uid, Prepared& prepared) {
  prepared.host_folder = std::make_unique<Staging>("dgp-sandbox-task");
  const fs::path folder = prepared.host_folder->path();
  if (folder.empty()) {
    prepared.failure = "sandbox: no temporary folder for the private folder";
    return;
  }
  prepared.extras.host_folder = folder.string();
  bool ok =
      copy_program(spec.argv.front(), folder / "bin" / fs::path(spec.argv.front()).filename());
  std::error_code error;
  for (const auto& name : spec.inputs) {
    if (fs::is_symlink(spec.work_dir / name, error)) ok = false;
    ok = ok && fs::copy_file(spec.work_dir / name, folder / name, error);
  }
  if (!ok) prepared.failure = "sandbox: cannot copy the program and inputs into the private folder";
  open_work_dir(folder, uid);
}

void prepare(SandboxMethod method, SandboxSpec& spec, int uid, Prepared& prepared) {
  if (spec.private_folder && method == SandboxMethod::RlimitsOnly) {
    stage_private_folder(spec, uid, prepared);
  } else if (spec.private_folder) {
    prepared.passed.push_back(-1);  // the result pipe's place, filled in by run_sandboxed
    pass_private_files(spec, prepared);
  } else {
    if (method != SandboxMethod::Bubblewrap && uid >= 0 && !others_can_run(spec.argv.front())) {
      prepared.program_copy = std::make_unique<Staging>("dgp-sandbox-program");
      const fs::path copy = prepared.program_copy->path() / fs::path(spec.argv.front()).filename();
      if (prepared.program_copy->path().empty() || !copy_program(spec.argv.front(), copy)) {
        prepared.failure = "sandbox: cannot copy " + spec.argv.front() + " where it may run";
      }
      spec.argv.front() = copy.string();
    }
    open_work_dir(spec.work_dir, uid);
  }
}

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
  Drain result;
  Clock::time_point deadline;
};

// Waits for the child and the end of its output, killing the tree at the deadline; after
// the child ended, whatever still holds the pipe (an escaped background process) is killed.
void watch(Watch& w, SandboxOutcome& outcome) {
  int status = 0;
  rusage usage{};
  bool reaped = false;
  while (!reaped || w.drain.fd >= 0 || w.result.fd >= 0) {
    const auto now = Clock::now();
    if (now >= w.deadline) {
      if (!reaped && !outcome.timed_out) {
        outcome.timed_out = true;
        kill_tree(w.pid, w.uid, true);
        w.deadline = now + std::chrono::seconds(2);  // for the output still in the pipe
      } else if (w.drain.fd >= 0 || w.result.fd >= 0) {
        w.drain.stop();  // it ended or was killed, yet a pipe stays open: give up
        w.result.stop();
        continue;
      } else {
        break;  // killed but not gone yet: the blocking wait below
      }
    }
    pollfd fds[3] = {
        {w.drain.fd, POLLIN, 0}, {w.result.fd, POLLIN, 0}, {reaped ? -1 : w.pidfd, POLLIN, 0}};
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(w.deadline - now).count();
    const long long most = w.pidfd < 0 ? 10 : 1000;  // no pidfd: poll for the exit
    if (poll(fds, 3, static_cast<int>(std::clamp<long long>(left, 1, most))) < 0 &&
        errno != EINTR) {
      break;
    }
    if (fds[0].revents != 0) w.drain.read_some();
    if (fds[1].revents != 0) w.result.read_some();
    if (!reaped && (fds[2].revents != 0 || w.pidfd < 0)) {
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
  w.drain.stop();
  w.result.stop();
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
  if (spec.inputs.size() > std::size_t(detail::kMaxInputs))
    throw InvalidInput("run_sandboxed: more than 5 inputs for a private folder");
  for (const auto& name : spec.inputs) {
    if (name.empty() || name.find_first_of("/'\"\\$` \n") != std::string::npos || name == "." ||
        name == "..")
      throw InvalidInput("run_sandboxed: an input must be a plain file name ('" + name + "')");
  }
}

// The result pipe's read end (non-blocking), its write end placed in `passed`; -1 if none.
int open_result_pipe(const SandboxSpec& spec, Prepared& prepared) {
  if (spec.result_bytes == 0) return -1;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    prepared.failure = std::string("sandbox: no pipe (") + std::strerror(errno) + ")";
    return -1;
  }
  if (prepared.passed.empty()) {
    prepared.passed.push_back(fds[1]);
  } else {
    prepared.passed.front() = fds[1];
  }
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  return fds[0];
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
  Prepared prepared;
  prepare(method, absolute, slot.uid(), prepared);
  const int result_fd = open_result_pipe(absolute, prepared);
  const auto plan = detail::make_plan(method, absolute, slot.uid(), prepared.extras);
  const auto start = Clock::now();
  int pipe_fds[2];
  if (!prepared.failure.empty() || pipe2(pipe_fds, O_CLOEXEC) != 0) {
    if (result_fd >= 0) close(result_fd);
    outcome.output = !prepared.failure.empty()
                         ? prepared.failure
                         : std::string("sandbox: no pipe (") + std::strerror(errno) + ")";
    return outcome;
  }
  const pid_t pid = detail::spawn_child(plan, pipe_fds[1], prepared.passed);
  const int fork_errno = errno;
  close(pipe_fds[1]);
  for (int& fd : prepared.passed) {
    if (fd >= 0) close(fd);
    fd = -1;
  }
  if (pid < 0) {
    close(pipe_fds[0]);
    if (result_fd >= 0) close(result_fd);
    outcome.output = std::string("sandbox: cannot fork (") + std::strerror(fork_errno) + ")";
    return outcome;
  }
  fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  const auto wall = std::chrono::duration<double>(std::max(spec.limits.wall_seconds, 0.01));
  Watch w{pid,
          pidfd,
          slot.uid(),
          method != SandboxMethod::RlimitsOnly,
          Drain{pipe_fds[0], &outcome.output, spec.limits.output_bytes, false, false},
          Drain{result_fd, &outcome.result, spec.result_bytes, true, false},
          start + std::chrono::duration_cast<Clock::duration>(wall)};
  watch(w, outcome);
  if (pidfd >= 0) close(pidfd);
  outcome.output_truncated = w.drain.truncated;
  outcome.result_too_large = w.result.truncated;
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

}  // namespace dgp::grader
