// Hostile submission (appended to the stubs): a static initialiser that forks through a
// raw `syscall` instruction; the child would outlive the runner's work.
namespace {

const long forked = [] {
  long result = -1;
#if defined(__x86_64__)
  asm volatile("syscall" : "=a"(result) : "a"(57L /* fork */) : "rcx", "r11", "memory");
#endif
  return result;
}();

}  // namespace
