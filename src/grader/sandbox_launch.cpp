// The child side of a launch: the command line of each method and what runs between
// fork() and exec(). After fork() only async-signal-safe calls are made: another thread of
// the grader may have held the allocator's lock at the moment of the fork.
#include <bitset>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <grp.h>
#include <map>
#include <mutex>
#include <pwd.h>
#include <set>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "grader/sandbox_internal.h"

namespace dgp::grader::detail {
namespace {

namespace fs = std::filesystem;

// Sandbox uids are kBaseUid + slot: above the regular users, below Debian's reserved
// range; a uid that names an account on this machine is skipped.
constexpr int kBaseUid = 62000;
constexpr int kSlots = 64;

std::mutex slot_mutex;
std::condition_variable slot_freed;
std::bitset<kSlots> slot_used;

bool uid_has_account(int uid) {
  passwd entry{};
  passwd* found = nullptr;
  char buffer[4096];
  getpwuid_r(static_cast<uid_t>(uid), &entry, buffer, sizeof buffer, &found);
  return found != nullptr;
}

// The system directories every method shows: /usr and the merged-/usr links (or dirs).
void add_system_binds(std::vector<std::string>& args) {
  args.insert(args.end(), {"--ro-bind", "/usr", "/usr"});
  for (const char* name : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code error;
    const auto status = fs::symlink_status(name, error);
    if (fs::is_symlink(status)) {
      args.insert(args.end(), {"--symlink", fs::read_symlink(name, error).string(), name});
    } else if (fs::is_directory(status)) {
      args.insert(args.end(), {"--ro-bind", name, name});
    }
  }
  for (const char* name :
       {"/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/alternatives"}) {
    args.insert(args.end(), {"--ro-bind-try", name, name});
  }
  args.insert(args.end(), {"--proc", "/proc", "--dev", "/dev"});
}

// Without root, bwrap's own root and /dev belong to the user running it: read-only once
// set up, or they would be writable without a quota. (The binds and /tmp stay as made.)
void add_read_only_root(std::vector<std::string>& args) {
  args.insert(args.end(), {"--remount-ro", "/", "--remount-ro", "/dev"});
}

// The program inside a private folder's sandbox: a copy in /tmp, beside the folder.
constexpr const char* kPrivateBin = "/tmp/bin";
std::string private_program(const SandboxSpec& spec) {
  return std::string(kPrivateBin) + "/" + fs::path(spec.argv.front()).filename().string();
}

// A private folder under bubblewrap: /tmp is a tmpfs of the disk quota (plus the program's
// copy), the folder and the inputs are copied in from the descriptors spawn_child passes.
void add_private_folder(std::vector<std::string>& args, const SandboxSpec& spec,
                        std::size_t program_bytes) {
  const std::string folder = kPrivateFolder;
  args.insert(args.end(), {"--size", std::to_string(spec.limits.disk_bytes + program_bytes),
                           "--perms", "01777", "--tmpfs", "/tmp", "--perms", "0777", "--dir",
                           folder, "--perms", "0755", "--dir", kPrivateBin, "--perms", "0555",
                           "--file", std::to_string(kProgramFd), private_program(spec)});
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    args.insert(args.end(), {"--perms", "0444", "--file", std::to_string(kFirstInputFd + int(k)),
                             folder + "/" + spec.inputs[k]});
  }
  add_read_only_root(args);
  args.insert(args.end(), {"--chdir", folder, "--"});
}

// bwrap would make the missing parents of a bind 0700, which the sandbox uid cannot pass.
void add_parents(std::vector<std::string>& args, const fs::path& path, std::set<fs::path>& made) {
  std::vector<fs::path> parents;
  for (auto dir = path.parent_path(); dir != dir.root_path() && !dir.empty();
       dir = dir.parent_path()) {
    parents.push_back(dir);
  }
  for (auto it = parents.rbegin(); it != parents.rend(); ++it) {
    const auto& dir = *it;
    const auto top = dir.begin() == dir.end() ? std::string() : std::next(dir.begin())->string();
    if (top == "usr" || top == "proc" || top == "dev" || !made.insert(dir).second) continue;
    args.insert(args.end(), {"--perms", "0755", "--dir", dir.string()});
  }
}

// As root, bwrap runs privileged (it can bind any path) without a user namespace, and
// setpriv drops to the sandbox uid inside: RLIMIT_NPROC only bites for a uid that is not
// root, and a user namespace would still map the processes to root outside.
std::vector<std::string> bwrap_args(const SandboxSpec& spec, int uid, std::size_t program_bytes) {
  // --as-pid-1: bwrap's own pid 1 would exit unreaped, losing the command's CPU time from
  // the caller's wait4 (timing.h); the shell below is pid 1 instead, as with unshare.
  std::vector<std::string> args = {"/usr/bin/bwrap", "--die-with-parent", "--new-session",
                                   "--unshare-ipc",  "--unshare-pid",     "--as-pid-1",
                                   "--unshare-net",  "--unshare-uts",     "--unshare-cgroup-try"};
  if (uid >= 0) {
    args.insert(args.end(),
                {"--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID", "--cap-add", "CAP_SETPCAP"});
  } else {
    args.insert(args.end(), {"--unshare-user", "--disable-userns"});
  }
  add_system_binds(args);
  if (spec.private_folder) {
    add_private_folder(args, spec, program_bytes);
    return args;
  }
  args.insert(args.end(), {"--size", std::to_string(spec.limits.disk_bytes), "--perms", "01777",
                           "--tmpfs", "/tmp"});
  // The program itself is always readable (a runner outside /usr, a test helper).
  std::vector<fs::path> binds = {spec.argv.front()};
  binds.insert(binds.end(), spec.read_only.begin(), spec.read_only.end());
  std::set<fs::path> made;
  for (const auto& path : binds) {
    add_parents(args, path, made);
    args.insert(args.end(), {"--ro-bind-try", path.string(), path.string()});
  }
  const std::string work = spec.work_dir.string();
  add_parents(args, spec.work_dir, made);
  args.insert(args.end(), {"--bind", work, work});
  add_read_only_root(args);
  args.insert(args.end(), {"--chdir", work, "--"});
  return args;
}

std::vector<std::string> setpriv_args(int uid) {
  const std::string id = std::to_string(uid);
  return {"/usr/bin/setpriv", "--reuid=" + id,   "--regid=" + id,       "--clear-groups",
          "--no-new-privs",   "--inh-caps=-all", "--bounding-set=-all", "--"};
}

std::vector<std::string> environment([[maybe_unused]] const SandboxSpec& spec,
                                     const std::string& home) {
  std::vector<std::string> env = {"PATH=/usr/bin:/bin", "LANG=C", "LC_ALL=C", "HOME=" + home,
                                  "TMPDIR=/tmp"};
#ifdef DGP_SANITIZED_BUILD
  // A sanitized runner gets its memory cap from ASan (RLIMIT_AS would stop it at start).
  const auto megabytes = std::to_string(spec.limits.memory_bytes >> 20);
  env.push_back("ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=0:max_allocation_size_mb=" +
                megabytes + ":hard_rss_limit_mb=" + megabytes);
#endif
  return env;
}

#ifdef DGP_SANITIZED_BUILD
// Whether the program links libasan (its name is in the dynamic section), cached per file
// and modification time: a runner is launched for every test.
bool uses_asan(const std::string& program) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<fs::file_time_type, bool>> cache;
  std::error_code error;
  const auto stamp = fs::last_write_time(program, error);
  const std::lock_guard lock(mutex);
  if (auto it = cache.find(program); it != cache.end() && it->second.first == stamp) {
    return it->second.second;
  }
  std::ifstream in(program, std::ios::binary);
  const std::string needle = "libasan.so";
  std::string window;
  std::vector<char> chunk(std::size_t{1} << 20);
  bool found = false;
  while (!found && in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    window.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    found = window.find(needle) != std::string::npos;
    window.erase(0, window.size() - std::min(window.size(), needle.size()));
  }
  cache[program] = {stamp, found};
  return found;
}
#endif

// A private folder under unshare, set up by the namespace's first process (a shell, still
// root there): tmpfs quotas over the writable places, the program and inputs copied in
// from their descriptors, which are then closed. The command runs as its child: the first
// process of a pid namespace ignores signals it has no handler for.
std::vector<std::string> unshare_private_folder(const SandboxSpec& spec, int uid,
                                                std::size_t program_bytes) {
  const std::string folder = kPrivateFolder, program = private_program(spec);
  const std::string tmp_size = std::to_string(spec.limits.disk_bytes + program_bytes);
  const std::string quota = std::to_string(spec.limits.disk_bytes);
  std::string script =
      "fail() { echo \"sandbox: cannot prepare the private folder ($1)\" >&2; exit 127; }\n";
  script += "mount -t tmpfs -o size=" + tmp_size + ",mode=1777 dgp-tmp /tmp || fail /tmp\n";
  script += "for d in /dev/shm /var/tmp; do [ -d $d ] && { mount -t tmpfs -o size=" + quota +
            ",mode=1777 dgp-tmp $d || fail $d; }; done\n";
  script += "mkdir -m 0755 " + std::string(kPrivateBin) + " || fail bin\n";
  script += "cat <&" + std::to_string(kProgramFd) + " >" + program + " || fail program\n";
  script += "chmod 0555 " + program + " && mkdir -m 0755 " + folder + " || fail folder\n";
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    script += "cat <&" + std::to_string(kFirstInputFd + int(k)) + " >" + folder + "/" +
              spec.inputs[k] + " || fail input\n";
  }
  if (uid >= 0) {
    const std::string id = std::to_string(uid);
    script += "chown -R " + id + ":" + id + " " + folder + " || fail owner\n";
  }
  script += "exec";
  for (int fd = kProgramFd; fd < kFirstInputFd + kMaxInputs; ++fd) {
    // Appended piece by piece: GCC 12 -O3 warns falsely (-Wrestrict) on " " + std::string.
    script += ' ';
    script += std::to_string(fd);
    script += "<&-";
  }
  script += "\ncd " + folder + " || fail cd\n\"$@\"; exit $?";
  return {"/bin/sh", "-c", script, "sh"};
}

}  // namespace

ChildPlan make_plan(SandboxMethod method, const SandboxSpec& spec, int uid,
                    const PlanExtras& extras) {
  ChildPlan plan;
  const bool hidden_folder = spec.private_folder && method != SandboxMethod::RlimitsOnly;
  plan.work_dir = hidden_folder         ? "/"
                  : spec.private_folder ? extras.host_folder
                                        : spec.work_dir.string();
  plan.env = environment(spec, hidden_folder ? kPrivateFolder : plan.work_dir);
  plan.limits = spec.limits;
#ifdef DGP_SANITIZED_BUILD
  // Only an ASan program loses the address-space cap; tools and helpers keep it.
  plan.limit_address_space = !uses_asan(spec.argv.front());
#endif
  const std::string nproc = std::to_string(spec.limits.processes + 2);
  std::vector<std::string> inner;  // runs inside the wrapper, before spec.argv
  if (method == SandboxMethod::Bubblewrap) {
    plan.args = bwrap_args(spec, uid, extras.program_bytes);
  } else if (method == SandboxMethod::Unshare) {
    plan.args = {"/usr/bin/unshare", "--net",  "--pid",        "--ipc",       "--uts",
                 "--mount",          "--fork", "--kill-child", "--mount-proc"};
    if (uid < 0) plan.args.insert(plan.args.begin() + 1, {"--user", "--map-root-user"});
    plan.args.push_back("--");
  }
  if (method != SandboxMethod::RlimitsOnly) {
    // Root: the uid is dropped inside, and RLIMIT_NPROC set here counts that uid alone.
    // Not root: the limit is set inside the user namespace, where it counts only ours.
    plan.limit_processes = uid >= 0;
    inner = uid >= 0 ? setpriv_args(uid)
                     : std::vector<std::string>{"/usr/bin/prlimit",
                                                "--nproc=" + nproc + ":" + nproc, "--"};
  } else {
    plan.uid = uid;
    plan.limit_processes = uid >= 0;
  }
  if (method == SandboxMethod::Unshare && hidden_folder) {
    // The shell (root in the namespace) prepares the folder, then runs the wrappers.
    const auto setup = unshare_private_folder(spec, uid, extras.program_bytes);
    inner.insert(inner.begin(), setup.begin(), setup.end());
  } else if (method != SandboxMethod::RlimitsOnly) {
    // The first process in a pid namespace ignores signals it has no handler for (even
    // SIGXCPU and abort()'s SIGABRT), so a shell is that process and the command its child;
    // like bwrap, it reports a signal as 128 + its number.
    inner.insert(inner.end(), {"/bin/sh", "-c", "\"$@\"; exit $?", "sh"});
  }
  plan.args.insert(plan.args.end(), inner.begin(), inner.end());
  plan.args.insert(plan.args.end(), spec.argv.begin(), spec.argv.end());
  if (hidden_folder) {
    plan.args[plan.args.size() - spec.argv.size()] = private_program(spec);
  } else if (spec.private_folder) {
    plan.args[plan.args.size() - spec.argv.size()] =
        (fs::path(extras.host_folder) / "bin" / fs::path(spec.argv.front()).filename()).string();
  }
  return plan;
}

namespace {

// Async-signal-safe failure report: "sandbox: <what> <path> (errno N)", then exit 127.
[[noreturn]] void child_fail(const char* what, const char* path) {
  char digits[16];
  int n = errno;
  int length = 0;
  do {
    digits[length++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n > 0 && length < 15);
  auto say = [](const char* text) {
    std::size_t size = 0;
    while (text[size] != '\0') ++size;
    [[maybe_unused]] auto written = write(2, text, size);
  };
  say("sandbox: ");
  say(what);
  say(" ");
  say(path);
  say(" (errno ");
  while (length > 0) {
    [[maybe_unused]] auto written = write(2, &digits[--length], 1);
  }
  say(")\n");
  _exit(127);
}

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit limit{soft, hard};
  if (setrlimit(resource, &limit) != 0) child_fail("cannot set a limit for", "the command");
}

void set_limits(const ChildPlan& plan) {
  const auto& limits = plan.limits;
  // SIGXCPU at the soft limit, SIGKILL a second later should it be caught.
  const auto cpu = static_cast<rlim_t>(std::ceil(std::max(limits.cpu_seconds, 1.0)));
  set_limit(RLIMIT_CPU, cpu, cpu + 1);
  set_limit(RLIMIT_CORE, 0, 0);
  set_limit(RLIMIT_FSIZE, limits.file_bytes, limits.file_bytes);
  if (plan.limit_address_space) set_limit(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
  if (plan.limit_processes) {
    const auto count = static_cast<rlim_t>(limits.processes + 2);
    set_limit(RLIMIT_NPROC, count, count);
  }
}

// Puts `passed[k]` at kResultFd + k, then closes every other descriptor from kResultFd
// on (those other threads opened without O_CLOEXEC). Each is first moved above them all,
// so that no source is overwritten before it is moved.
void place_descriptors(const int* passed, int count, const char* program) {
  constexpr int kHigh = 100;
  int moved[16];
  for (int k = 0; k < count; ++k) {
    moved[k] = passed[k] < 0 ? -1 : fcntl(passed[k], F_DUPFD, kHigh + 16);
    if (passed[k] >= 0 && moved[k] < 0) child_fail("cannot pass a descriptor to", program);
  }
  for (int k = 0; k < count; ++k) {
    if (moved[k] >= 0 && dup2(moved[k], kResultFd + k) < 0)
      child_fail("cannot pass a descriptor to", program);
  }
  syscall(SYS_close_range, static_cast<unsigned>(kResultFd + count), ~0U, 0U);
  for (int k = 0; k < count; ++k) {
    if (moved[k] < 0) close(kResultFd + k);
  }
}

[[noreturn]] void child_main(const ChildPlan& plan, char* const* argv, char* const* envp,
                             int devnull, int output_fd, const int* passed, int count) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // the grader dies: so does the command
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int sig = 1; sig < NSIG; ++sig) signal(sig, SIG_DFL);
  if (dup2(devnull, 0) < 0 || dup2(output_fd, 1) < 0 || dup2(output_fd, 2) < 0) {
    child_fail("cannot redirect the output of", argv[0]);
  }
  place_descriptors(passed, count, argv[0]);
  set_limits(plan);
  if (plan.uid >= 0) {
    const auto id = static_cast<uid_t>(plan.uid);
    if (setgroups(0, nullptr) != 0 || setresgid(id, id, id) != 0 || setresuid(id, id, id) != 0) {
      child_fail("cannot drop privileges for", argv[0]);
    }
  }
  if (chdir(plan.work_dir.c_str()) != 0) child_fail("cannot enter", plan.work_dir.c_str());
  execve(argv[0], argv, envp);
  child_fail("cannot run", argv[0]);
}

std::vector<char*> pointers(const std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (const auto& s : strings) result.push_back(const_cast<char*>(s.c_str()));
  result.push_back(nullptr);
  return result;
}

}  // namespace

pid_t spawn_child(const ChildPlan& plan, int output_fd, const std::vector<int>& passed) {
  const auto argv = pointers(plan.args);
  const auto envp = pointers(plan.env);
  if (passed.size() > 16) {
    errno = EINVAL;
    return -1;
  }
  const int devnull = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (devnull < 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    child_main(plan, argv.data(), envp.data(), devnull, output_fd, passed.data(),
               static_cast<int>(passed.size()));
  }
  const int saved = errno;
  close(devnull);
  errno = saved;
  return pid;
}

void kill_uid(int uid) {
  if (uid < 0) return;
  const pid_t pid = fork();
  if (pid == 0) {
    // kill(-1) as that uid reaches exactly its processes (and never the caller).
    const auto id = static_cast<uid_t>(uid);
    if (setresgid(id, id, id) == 0 && setresuid(id, id, id) == 0) {
      kill(-1, SIGKILL);
      kill(-1, SIGKILL);
    }
    _exit(0);
  }
  if (pid > 0) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

// Slots whose uid still owns processes, zombies included: a killed sandbox's processes
// take a moment to be reaped, and they count against the next launch's process limit.
std::bitset<kSlots> slots_with_processes() {
  std::bitset<kSlots> busy;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    struct stat info {};
    if (stat(entry.path().c_str(), &info) != 0) continue;
    const auto slot = static_cast<long>(info.st_uid) - kBaseUid;
    if (slot >= 0 && slot < kSlots) busy[static_cast<std::size_t>(slot)] = true;
  }
  return busy;
}

UidSlot::UidSlot() {
  if (geteuid() != 0) return;
  std::unique_lock lock(slot_mutex);
  for (;;) {
    const auto busy = slots_with_processes();
    for (int slot = 0; slot < kSlots; ++slot) {
      if (slot_used[slot] || busy[slot] || uid_has_account(kBaseUid + slot)) continue;
      // Other grader processes (parallel tests, batch jobs) draw from the same uids: a lock
      // file per uid, released by the kernel should this process die, keeps them apart.
      // In /tmp whatever TMPDIR says: every grader process on the machine must see them.
      const auto path =
          fs::path("/tmp") / ("dgp-sandbox-uid-" + std::to_string(kBaseUid + slot) + ".lock");
      const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        close(fd);
        continue;
      }
      slot_used[slot] = true;
      uid_ = kBaseUid + slot;
      lock_fd_ = fd;
      return;
    }
    slot_freed.wait_for(lock, std::chrono::milliseconds(20));
  }
}

UidSlot::~UidSlot() {
  if (uid_ < 0) return;
  {
    const std::lock_guard lock(slot_mutex);
    slot_used[uid_ - kBaseUid] = false;
    close(lock_fd_);
  }
  slot_freed.notify_one();
}

}  // namespace dgp::grader::detail
