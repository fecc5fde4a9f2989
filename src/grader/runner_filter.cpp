// The runner's seccomp filter (issue 10 §1), installed by a constructor that runs before
// any student code: a student object may hold ordinary static initialisers only (the
// symbol check refuses prioritised constructors, .preinit_array and indirect functions),
// and those run after every prioritised constructor. A refused system call raises SIGSYS;
// the handler names it on stderr and exits with kRefusedSyscallExit, which the judge turns
// into "the sandbox refused system call `execve`".
#include "grader/runner_filter.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <sched.h>
#include <seccomp.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace {

struct Refused {
  int number;
  const char* name;
};

// Programs, processes, sockets, debugging and namespaces. clone is refused only without
// CLONE_THREAD (below), so threads still work.
constexpr Refused kRefused[] = {{SYS_execve, "execve"},
                                {SYS_execveat, "execveat"},
                                {SYS_fork, "fork"},
                                {SYS_vfork, "vfork"},
                                {SYS_socket, "socket"},
                                {SYS_socketpair, "socketpair"},
                                {SYS_connect, "connect"},
                                {SYS_bind, "bind"},
                                {SYS_listen, "listen"},
                                {SYS_accept, "accept"},
                                {SYS_accept4, "accept4"},
                                {SYS_ptrace, "ptrace"},
                                {SYS_mount, "mount"},
                                {SYS_umount2, "umount2"},
                                {SYS_unshare, "unshare"},
                                {SYS_setns, "setns"},
                                {SYS_pivot_root, "pivot_root"},
                                {SYS_clone, "clone"},
                                {SYS_process_vm_writev, "process_vm_writev"}};

void write_text(const char* text) {
  const std::size_t size = std::strlen(text);
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = write(STDERR_FILENO, text + done, size - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Async-signal-safe: a table look-up, write and _exit.
void on_refused(int, siginfo_t* info, void*) {
  const char* name = "unknown";
  for (const Refused& refused : kRefused)
    if (refused.number == info->si_syscall) name = refused.name;
  write_text("dgp-runner: ");
  write_text(dgp::grader::kRefusedSyscallPhrase);
  write_text(name);
  write_text("`\n");
  _exit(dgp::grader::kRefusedSyscallExit);
}

bool install_filter() {
  struct sigaction action {};
  action.sa_sigaction = on_refused;
  action.sa_flags = SA_SIGINFO;
  if (sigaction(SIGSYS, &action, nullptr) != 0) return false;
  scmp_filter_ctx filter = seccomp_init(SCMP_ACT_ALLOW);
  if (filter == nullptr) return false;
  bool ok = true;
  for (const Refused& refused : kRefused) {
    if (refused.number == SYS_clone) {
      ok = ok && seccomp_rule_add(filter, SCMP_ACT_TRAP, SYS_clone, 1,
                                  SCMP_A0(SCMP_CMP_MASKED_EQ, CLONE_THREAD, 0)) == 0;
    } else {
      ok = ok && seccomp_rule_add(filter, SCMP_ACT_TRAP, refused.number, 0) == 0;
    }
  }
  // clone3's flags live in memory the filter cannot read: ENOSYS makes glibc use clone.
  ok = ok && seccomp_rule_add(filter, SCMP_ACT_ERRNO(ENOSYS), SYS_clone3, 0) == 0;
  // The handler above stays the handler.
  ok = ok && seccomp_rule_add(filter, SCMP_ACT_ERRNO(EPERM), SYS_rt_sigaction, 1,
                              SCMP_A0(SCMP_CMP_EQ, SIGSYS)) == 0;
  ok = ok && seccomp_load(filter) == 0;
  seccomp_release(filter);
  return ok;
}

// A runner without its filter must not run a submission's code.
__attribute__((constructor(dgp::grader::kRunnerFilterPriority))) void filter_before_student_code() {
  if (!install_filter()) {
    write_text("dgp-runner: cannot install the sandbox's system call filter\n");
    _exit(2);
  }
}

}  // namespace

#ifdef __SANITIZE_ADDRESS__
// LeakSanitizer's exit check stops the world with clone and ptrace, which the filter
// refuses: the runner is checked for leaks by the framework's own tests, not here.
extern "C" int __lsan_is_turned_off() { return 1; }
#endif
