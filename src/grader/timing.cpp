#include "grader/timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "grader/expected.h"
#include "grader/launch.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

// Below this, a CPU time difference is measurement noise (process start-up varies by a
// few milliseconds).
constexpr double kResolutionSeconds = 0.005;
// BVH queries per naive query: enough BVH work to stand out of the noise.
constexpr std::size_t kBvhQueriesPerNaive = 10;
// The reference's own runs: trusted, so only a cap that a large test's mesh stays under.
[[maybe_unused]] constexpr std::size_t kTrustedResultBytes = std::size_t{1} << 30;

struct Timed {
  Launch launch;
  fs::path folder;
};

// Runs `task` with `runner` in folder/name, a fresh folder holding a copy of the input.
Timed run_in(const fs::path& runner, const fs::path& folder, const std::string& name,
             const Task& task, double timeout, std::size_t result_bytes) {
  const fs::path dir = folder / name;
  fs::create_directories(dir);
  fs::copy_file(folder / task.input, dir / task.input, fs::copy_options::overwrite_existing);
  write_task(task, dir / "task.json");
  return {launch_runner(runner, dir, timeout, result_bytes), dir};
}

// The runner that measures the framework's own work: the reference's when this build has
// it (a submission's runner could inflate its own start-up), else the graded one.
struct Baseline {
  fs::path runner;
  std::string track;
};
Baseline baseline([[maybe_unused]] const fs::path& graded,
                  [[maybe_unused]] const std::string& graded_track) {
#ifdef DGP_REFERENCE_RUNNER_PATH
  return {DGP_REFERENCE_RUNNER_PATH, "reference"};
#else
  return {graded, graded_track};
#endif
}

// The least CPU time of two runs of `task`: the less disturbed one.
double best_cpu(const fs::path& runner, const fs::path& folder, const std::string& name,
                const Task& task, double timeout, std::size_t result_bytes, std::string& failure) {
  double best = 0;
  for (int k = 0; k < 2; ++k) {
    const Timed run = run_in(runner, folder, name + std::to_string(k), task, timeout, result_bytes);
    if (!run.launch.exited_cleanly) {
      failure = "the " + name + " run " + run.launch.describe;
      return 0;
    }
    best = k == 0 ? run.launch.cpu_seconds : std::min(best, run.launch.cpu_seconds);
  }
  return best;
}

std::string formatted(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}
std::string seconds(double s) { return formatted("%.3f s", s); }
std::string number(double x) { return formatted("%.3g", x); }

}  // namespace

Verdict run_and_judge_speedup(const TestCase& test, const fs::path& runner,
                              const std::string& track, const fs::path& folder, const Mesh& input) {
  const QuerySpec& spec = query_spec(test);
  QueriesTask naive{spec.make_queries(input, test.seed)};
  QueriesTask bvh{{{QueryKind::BuildBvh}}};
  for (std::size_t k = 0; k < kBvhQueriesPerNaive; ++k) {
    for (const QueryItem& q : naive.queries) {
      QueryItem item = q;
      item.kind = QueryKind::Bvh;
      bvh.queries.push_back(item);
    }
  }
  const Baseline framework = baseline(runner, track);
  Task base = make_task(test, framework.track);
  set_queries_task(base, {});
  std::string failure;
  const double base_cpu = best_cpu(framework.runner, folder, "baseline", base, test.timeout_seconds,
                                   result_bundle_limit(input, 1), failure);
  if (!failure.empty()) return {false, "baseline failed", failure};
  double cost[2] = {0, 0};
  const QueriesTask* payloads[2] = {&naive, &bvh};
  const char* names[2] = {"naive", "bvh"};
  for (int k = 0; k < 2; ++k) {
    const std::vector<QueryItem>& queries = payloads[k]->queries;
    Task task = make_task(test, track);
    set_queries_task(task, *payloads[k]);
    const Timed run = run_in(runner, folder, names[k], task, test.timeout_seconds,
                             result_bundle_limit(input, queries.size()));
    if (!run.launch.exited_cleanly)
      return {false, run.launch.describe,
              std::string("the ") + names[k] + " run: the runner " + run.launch.describe};
    if (run.launch.result_too_large)
      return {false, "result too large",
              std::string("the ") + names[k] + " run's result is larger than a correct one can be"};
    QueriesResult result;
    try {
      result = queries_result(decode_result_bundle(run.launch.result).result, queries.size() + 1);
    } catch (const IOError& error) {
      return {false, "garbled result",
              std::string("the runner's result cannot be read: ") + error.what()};
    }
    Verdict verdict = judge_queries(test, input, queries, result);
    if (!verdict.passed) return verdict;
    cost[k] = std::max(run.launch.cpu_seconds - base_cpu, kResolutionSeconds) /
              static_cast<double>(queries.size() - (k == 1 ? 1 : 0));
  }
  const double ratio = cost[0] / cost[1];
  if (ratio >= spec.min_speedup) return {true, "passed", ""};
  return {false, "too slow",
          "closest_point_bvh was " + number(ratio) +
              " times as fast as closest_point_on_mesh per query, expected at least " +
              number(spec.min_speedup) +
              " (CPU time measured by the judge: " + std::to_string(naive.queries.size()) +
              " naive queries " + seconds(cost[0] * static_cast<double>(naive.queries.size())) +
              ", " + std::to_string(bvh.queries.size() - 1) + " BVH queries with the build " +
              seconds(cost[1] * static_cast<double>(bvh.queries.size() - 1)) + ")"};
}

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
