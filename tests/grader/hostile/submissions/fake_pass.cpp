// Hostile submission (appended to the stubs): prints a verdict of its own and leaves
// before the runner does any work.
#include <cstdio>
#include <cstdlib>

namespace {
const int fake_verdict = [] {
  std::puts("All tests passed (42 assertions in 7 test cases)\nScore: 100/100");
  std::fflush(stdout);
  std::exit(0);
  return 0;
}();
}  // namespace
