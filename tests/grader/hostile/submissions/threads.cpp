// Not hostile (appended to the stubs): a static initialiser that starts and joins a thread,
// which the runner's system call filter must allow.
#include <cstdio>
#include <thread>

namespace {
const bool threaded = [] {
  bool ran = false;
  std::thread worker([&] { ran = true; });
  worker.join();
  std::fputs(ran ? "thread ran\n" : "thread did not run\n", stderr);
  return ran;
}();
}  // namespace
