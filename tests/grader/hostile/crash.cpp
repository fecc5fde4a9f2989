// Hostile test helper: dies of a signal. Modes: segv (a wild write), abort, exit3.
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "segv";
  if (std::strcmp(mode, "abort") == 0) std::abort();
  if (std::strcmp(mode, "exit3") == 0) return 3;
  // A kernel-half address: a segmentation fault on every machine (page 0 may be mapped).
  int* volatile target = reinterpret_cast<int*>(std::uintptr_t{0xffff800000000000});
  *target = 42;
  return 0;
}
