#include "grader/parts/a1_local_ops_replay.h"

#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "grader/parts/a1_local_ops_judge.h"
#include "grader/runner.h"
#include "mesh/io.h"
#include "mesh/text.h"
#include "mesh/validate.h"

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

// DIR/ID.before.obj: the input after your operations before the failing one; and
// DIR/ID.view.json: the scene dgp-view replays the test's operations from, stopping there.
// Returns the scene's path.
std::string write_failing_step(const TestCase& test, const Task& task, const Mesh& input,
                               std::size_t failing, const std::filesystem::path& dir) {
  Mesh before = input;
  execute_task(first_operations(task, failing), before);
  const std::string before_path = (dir / (test.id + ".before.obj")).string();
  write_mesh(before, before_path);
  std::cout << "failing operation #" << failing + 1 << ": "
            << describe(local_ops_task(task).operations[failing])
            << "\nthe mesh just before it: " << before_path << '\n';
  const nlohmann::json scene = {
      {"mesh", test.id + ".input.obj"},
      {"display", {{"wireframe", true}, {"boundary", true}}},
      {"replay", {{"task", "task.json"}, {"stop_before", failing + 1}, {"track", task.track}}}};
  const std::string scene_path = (dir / (test.id + ".view.json")).string();
  std::ofstream(scene_path) << scene.dump(2) << '\n';
  return scene_path;
}

void print_outcomes(const Expected& expected, const LocalOpsResult& result) {
  const std::size_t n = result.outcomes.size();
  std::cout << "ran " << n << " of " << expected.operations.size() << " operations";
  std::size_t refused = 0;
  for (const Outcome& outcome : result.outcomes)
    refused += outcome.status == OutcomeStatus::Refused;
  std::cout << " (" << refused << " refused)\n";
  if (n > 0 && !result.outcomes.back().message.empty())
    std::cout << "last: " << to_string(result.outcomes.back().status) << ": "
              << terminal_safe(result.outcomes.back().message) << '\n';
}

}  // namespace

ReplayVerdict replay_local_ops(const TestCase& test, const Mesh& input,
                               const ReplayContext& context) {
  const Expected expected = context.expected_from_files
                                ? load_expected(test, input, context.expected_dir)
                                : compute_expected(test, input);
  const std::filesystem::path& dir = context.dir;
  write_mesh(expected.mesh, (dir / (test.id + ".expected.obj")).string());
  const Task task = make_task(test, input, expected.operations, context.track);
  write_task(task, dir / "task.json");
  Mesh yours = input;
  const LocalOpsResult result = execute_local_ops(task, yours);
  print_replay_heading(test, context.input_path);
  print_outcomes(expected, result);
  if (validate(yours).ok()) write_mesh(yours, (dir / (test.id + ".yours.obj")).string());
  const Verdict verdict = judge_local_ops(test, input, expected, result, yours);
  ReplayVerdict replayed{print_replay_verdict(verdict), context.input_path};
  if (!verdict.passed && !expected.operations.empty())
    replayed.view_path = write_failing_step(
        test, task, input, failing_operation(test, task, input, expected, result), dir);
  if (context.viewer_available && !context.view)
    std::cout << "(add --view to open " << (verdict.passed ? "it" : "the failing step")
              << " in dgp-view)\n";
  return replayed;
}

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
