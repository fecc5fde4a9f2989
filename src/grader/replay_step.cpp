#include "grader/replay_step.h"

#include <optional>

#include "grader/judge.h"
#include "grader/runner.h"

namespace dgp::grader {
namespace {

// The first operation (from 0) whose outcome failed or differs from the reference's;
// nullopt when every outcome agrees (only a mesh differs).
std::optional<std::size_t> first_failed_outcome(const Expected& expected,
                                                const LocalOpsResult& result) {
  for (std::size_t k = 0; k < result.outcomes.size(); ++k) {
    const Outcome& yours = result.outcomes[k];
    if (yours.status != OutcomeStatus::Returned && yours.status != OutcomeStatus::Refused) return k;
    if (k >= expected.outcomes.size()) return k;
    const Outcome& reference = expected.outcomes[k];
    if (yours.status != reference.status ||
        (yours.element && reference.element && yours.element->kind != reference.element->kind))
      return k;
  }
  return std::nullopt;
}

}  // namespace

bool meshes_differ_after(const TestCase& test, const Task& task, const Mesh& input, std::size_t k) {
  const auto run = [&](const std::string& track, Mesh& mesh) {
    Task prefix = first_operations(task, k + 1);
    prefix.track = track;
    if (track == "reference") prefix.local_ops_track = "";
    mesh = input;
    return execute_local_ops(prefix, mesh);
  };
  Mesh yours, reference;
  const LocalOpsResult your_run = run(task.track, yours);
  const LocalOpsResult reference_run = run("reference", reference);
  if (your_run.outcomes.size() != k + 1 || reference_run.outcomes.size() != k + 1) return true;
  return !judge_mesh(test, yours, reference, &your_run.outcomes.back(),
                     &reference_run.outcomes.back())
              .passed;
}

std::size_t failing_operation(const Expected& expected, const LocalOpsResult& result,
                              const std::function<bool(std::size_t)>& differs_after) {
  if (const auto k = first_failed_outcome(expected, result)) return *k;
  std::size_t last = result.outcomes.empty() ? 0 : result.outcomes.size() - 1;
  std::size_t lo = 0;  // the answer is in [lo, last]
  while (lo < last) {
    const std::size_t mid = lo + (last - lo) / 2;
    if (differs_after(mid))
      last = mid;
    else
      lo = mid + 1;
  }
  return last;
}

std::size_t failing_operation(const TestCase& test, const Task& task, const Mesh& input,
                              const Expected& expected, const LocalOpsResult& result) {
  if (!reference_available())  // nothing to compare with: the last operation
    return failing_operation(expected, result,
                             [&](std::size_t k) { return k + 1 >= result.outcomes.size(); });
  return failing_operation(
      expected, result, [&](std::size_t k) { return meshes_differ_after(test, task, input, k); });
}

}  // namespace dgp::grader
