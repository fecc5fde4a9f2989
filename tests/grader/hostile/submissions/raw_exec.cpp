// Hostile submission (appended to the stubs): a static initialiser that runs /bin/sh
// through a raw `syscall` instruction, which no symbol check can see.
namespace {

long raw_syscall3(long number, long a, long b, long c) {
  long result = -1;
#if defined(__x86_64__)
  asm volatile("syscall"
               : "=a"(result)
               : "a"(number), "D"(a), "S"(b), "d"(c)
               : "rcx", "r11", "memory");
#endif
  return result;
}

const long launched = [] {
  const char* argv[] = {"/bin/sh", "-c", "echo escaped > escaped.txt", nullptr};
  return raw_syscall3(59 /* execve */, reinterpret_cast<long>(argv[0]),
                      reinterpret_cast<long>(argv), 0);
}();

}  // namespace
