// Part A1's cost tests: the operations timed against the reference's (timing.h).

#include <algorithm>

#include "grader/parts/a1_local_ops_judge.h"
#include "grader/timing.h"

namespace dgp::grader {

namespace fs = std::filesystem;
using namespace timing;

Verdict judge_cost([[maybe_unused]] const TestCase& test, [[maybe_unused]] const Task& task,
                   [[maybe_unused]] const fs::path& folder, [[maybe_unused]] double your_cpu,
                   [[maybe_unused]] const fs::path& your_runner,
                   [[maybe_unused]] std::size_t your_result_bytes) {
#ifndef DGP_REFERENCE_RUNNER_PATH
  return {false, "no reference runner", "the cost test needs the reference's runner"};
#else
  Task reference = task;
  reference.track = "reference";
  const Task base = first_operations(reference, 0);
  std::string failure;
  const double base_cpu = best_cpu(DGP_REFERENCE_RUNNER_PATH, folder, "baseline", base,
                                   test.timeout_seconds, kTrustedResultBytes, failure);
  const double reference_cpu =
      failure.empty() ? best_cpu(DGP_REFERENCE_RUNNER_PATH, folder, "reference", reference,
                                 test.timeout_seconds, kTrustedResultBytes, failure)
                      : 0;
  if (!failure.empty()) return {false, "baseline failed", failure};
  const double reference_cost = std::max(reference_cpu - base_cpu, kResolutionSeconds);
  double your_cost = your_cpu - base_cpu;
  const double cost_factor = local_ops_spec(test).cost_factor;
  if (your_cost > cost_factor * reference_cost) {  // CPU time is noisy on a loaded machine
    std::string again;
    const double best = best_cpu(your_runner, folder, "yours", task, test.timeout_seconds,
                                 your_result_bytes, again);
    if (again.empty()) your_cost = std::min(your_cpu, best) - base_cpu;
  }
  if (your_cost <= cost_factor * reference_cost) return {true, "passed", ""};
  return {false, "too slow",
          "your " + std::to_string(local_ops_task(task).operations.size()) + " operations took " +
              seconds(your_cost) + " of CPU time, the reference's " + seconds(reference_cost) +
              "; the budget is " + number(cost_factor) +
              " times the reference's (CPU time measured by the judge, start-up taken off; "
              "an operation that scans the whole mesh is too slow)"};
#endif
}

}  // namespace dgp::grader
