#pragma once
// Runs one untrusted command (the grader's runner, or the compiler on a submission) in a
// sandbox: bubblewrap when installed, otherwise unshare + setpriv + prlimit, otherwise
// rlimits alone (with a warning). Always: CPU and wall-clock limits with a kill of the
// whole process tree, memory, file-size and process-count limits, no core dumps, and the
// output captured up to a cap. Whatever the command does, run_sandboxed() returns.
// A command whose files must not be trusted (the runner) gets a private folder: a fresh,
// size-limited tmpfs at a fixed path holding copies of its inputs and of its program, so
// that neither a host path nor another sandbox's folder is visible; what it reports comes
// back over a pipe (fd 3), never through a file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace dgp::grader {

struct SandboxLimits {
  double cpu_seconds = 10;
  double wall_seconds = 20;
  std::size_t memory_bytes = std::size_t{2} << 30;  // address space
  std::size_t file_bytes = std::size_t{256} << 20;  // largest file it may write
  int processes = 32;                               // fork bombs stop here
  std::size_t output_bytes = std::size_t{1} << 20;  // stdout + stderr kept
  // All it may write in its temporary places (/tmp, /dev/shm, /var/tmp and a private
  // folder): each is a tmpfs of this size. The rlimits method has no such quota.
  std::size_t disk_bytes = std::size_t{256} << 20;
};

// Where a private folder is seen inside the sandbox (bubblewrap and unshare): the working
// directory, HOME, and the only path the command learns.
inline constexpr const char* kPrivateFolder = "/tmp/task";
// The command's end of the result pipe (SandboxSpec::result_bytes).
inline constexpr int kResultFd = 3;

struct SandboxSpec {
  std::vector<std::string> argv;  // argv[0] is an absolute path
  // The only writable place, and the working directory. Inside the sandbox it is seen at
  // the same path.
  std::filesystem::path work_dir;
  // Extra paths the command may read (the runner binary, framework headers, ...). System
  // directories (/usr, /lib, ...) are always readable; the rest of the file system is not,
  // where the method allows hiding it.
  std::vector<std::filesystem::path> read_only;
  SandboxLimits limits;
  // When set, the command runs in a private folder instead of work_dir (read_only is not
  // shown): copies of the files `inputs` (names in work_dir) and of argv[0] are put there,
  // and nothing it writes comes back. Under rlimits alone the folder is a fresh host
  // directory (no quota, and its path is visible).
  bool private_folder = false;
  std::vector<std::string> inputs;
  // When > 0, fd kResultFd of the command is a pipe; what it writes there, up to this many
  // bytes, is SandboxOutcome::result. More is refused (result_too_large) and the pipe closed.
  std::size_t result_bytes = 0;
};

enum class SandboxMethod { Bubblewrap, Unshare, RlimitsOnly };
const char* to_string(SandboxMethod method);  // "bubblewrap", "unshare", "rlimits"

struct SandboxOutcome {
  SandboxMethod method = SandboxMethod::RlimitsOnly;
  int exit_code = -1;      // when it exited normally, else -1
  int signal = 0;          // the signal that killed it, else 0
  bool timed_out = false;  // wall clock: killed by us
  bool cpu_exceeded = false;
  bool output_truncated = false;
  std::string output;  // stdout and stderr, interleaved, at most limits.output_bytes
  std::string result;  // what came through the result pipe (SandboxSpec::result_bytes)
  bool result_too_large = false;
  double wall_seconds = 0;
  double cpu_seconds = 0;  // user + system time of it and its waited-for children (wait4)
  SandboxLimits limits;    // the limits it ran under (for describe())

  bool exited_cleanly() const { return exit_code == 0 && signal == 0 && !timed_out; }
  // One phrase: "exited with code 3", "killed by SIGSEGV (segmentation fault)",
  // "timed out after 5 s (wall clock)", "CPU limit of 10 s exceeded", ...
  std::string describe() const;
};

// The best method this machine supports, probed once (a trial launch) and cached. The
// environment variable DGP_SANDBOX=bwrap|unshare|rlimits asks for a weaker one.
SandboxMethod sandbox_method();
// Why a weaker method was chosen, or "" for bubblewrap: for GradeReport::warnings.
std::string sandbox_warning();

// Runs spec.argv in the sandbox and waits for it (or kills it). \throw InvalidInput when
// argv is empty or work_dir does not exist; never for anything the command does. Run as
// root, the command runs as a uid of its own (62000 + slot) that is given work_dir and its
// contents; directories above it inside the temporary directory get o+x. Thread-safe.
// Its environment: PATH=/usr/bin:/bin, LANG/LC_ALL=C, HOME=its working directory,
// TMPDIR=/tmp. Where the sandbox uid cannot reach argv[0] (a checkout in a private
// folder), a copy of it runs instead.
SandboxOutcome run_sandboxed(const SandboxSpec& spec);

// The same with a chosen method and no fallback (tests, DGP_SANDBOX): a method this
// machine lacks gives an outcome that did not exit cleanly. \throw InvalidInput as above.
SandboxOutcome run_sandboxed(const SandboxSpec& spec, SandboxMethod method);
// A trial launch of /bin/true with `method`: "" when it works, else why not. [one launch]
std::string sandbox_trial(SandboxMethod method);

}  // namespace dgp::grader
