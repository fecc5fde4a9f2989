#pragma once
// What the runner's seccomp filter (runner_filter.cpp) and the judge agree on.

namespace dgp::grader {

// The filter is installed by a constructor of this priority, before the ordinary static
// initialisers of any object; GCC's sanitizer module constructors use kSanitizerPriority.
// The symbol check (symbols.cpp) refuses every other prioritised constructor.
constexpr int kRunnerFilterPriority = 101;
constexpr int kSanitizerPriority = 99;

// The runner's exit code after the filter refused a system call; it has then printed
// "the sandbox refused system call `NAME`".
constexpr int kRefusedSyscallExit = 121;
constexpr const char* kRefusedSyscallPhrase = "the sandbox refused system call `";

}  // namespace dgp::grader
