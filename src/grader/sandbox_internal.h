#pragma once
// Private pieces of the sandbox (sandbox*.cpp): the command line of each method, the
// process launched after fork(), and the pool of unprivileged uids.

#include <string>
#include <sys/types.h>
#include <vector>

#include "grader/sandbox.h"

namespace dgp::grader::detail {

// Everything the child needs, prepared before fork(): after fork() only async-signal-safe
// calls are made, since other threads may hold locks.
struct ChildPlan {
  std::vector<std::string> args;  // the full command: wrappers, then spec.argv
  std::vector<std::string> env;   // "NAME=value"
  std::string work_dir;
  int uid = -1;  // drop to this uid (and gid) when >= 0
  bool limit_address_space = true;
  bool limit_processes = false;  // set RLIMIT_NPROC here (only after a uid drop bites)
  SandboxLimits limits;
};

// The descriptors a private folder's files come in by (bubblewrap and unshare copy them
// into the folder, then close them): the program at kProgramFd, input k at kFirstInputFd + k.
inline constexpr int kProgramFd = kResultFd + 1;
inline constexpr int kFirstInputFd = kProgramFd + 1;
inline constexpr int kMaxInputs = 5;  // the shell names descriptors by one digit

// What make_plan needs beyond the spec: the program's size (the private folder's quota
// grows by it), and for rlimits the host folder standing in for the private one.
struct PlanExtras {
  std::size_t program_bytes = 0;
  std::string host_folder;
};

// The plan for `spec` under `method`, run as `uid` (-1: stay as we are). [O(argv)]
ChildPlan make_plan(SandboxMethod method, const SandboxSpec& spec, int uid,
                    const PlanExtras& extras = {});

// Forks and execs the plan with stdin /dev/null, stdout+stderr on `output_fd`, and
// `passed[k]` (when >= 0) as descriptor kResultFd + k, in its own process group. Returns
// the pid, or -1 (errno set) when fork() fails.
pid_t spawn_child(const ChildPlan& plan, int output_fd, const std::vector<int>& passed = {});

// Kills every process of `uid` (a sandbox uid): what escaped the process group. [1 fork]
void kill_uid(int uid);

// An unprivileged uid of its own for one launch (62000 + slot, 64 slots, held with a lock
// file across processes), so that concurrent launches neither share a process count nor
// kill each other; -1 when not root (nothing to drop to).
class UidSlot {
 public:
  UidSlot();
  ~UidSlot();
  UidSlot(const UidSlot&) = delete;
  UidSlot& operator=(const UidSlot&) = delete;
  int uid() const { return uid_; }

 private:
  int uid_ = -1;
  int lock_fd_ = -1;
};

}  // namespace dgp::grader::detail
