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

// The plan for `spec` under `method`, run as `uid` (-1: stay as we are). [O(argv)]
ChildPlan make_plan(SandboxMethod method, const SandboxSpec& spec, int uid);

// Forks and execs the plan with stdin /dev/null and stdout+stderr on `output_fd`, in its
// own process group. Returns the pid, or -1 (errno set) when fork() fails.
pid_t spawn_child(const ChildPlan& plan, int output_fd);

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
