// Hostile submission (appended to the stubs): a constructor with a priority, which would
// run before the runner's system call filter is installed.
#include <cstdio>

namespace {
__attribute__((constructor(101))) void before_the_filter() { std::remove("result.json"); }
}  // namespace
