// Part A6's speed-up tests: naive and BVH queries timed by the judge (timing.h).

#include <algorithm>

#include "grader/expected.h"
#include "grader/parts/a6_queries_judge.h"
#include "grader/timing.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;
using namespace timing;

// BVH queries per naive query: enough BVH work to stand out of the noise.
constexpr std::size_t kBvhQueriesPerNaive = 10;

// The BVH query answering a naive one: closest points (§5) or self-intersections (§7.3).
QueryKind through_bvh(QueryKind naive) {
  return naive == QueryKind::SelfNaive ? QueryKind::SelfBvh : QueryKind::Bvh;
}
const char* function_of(QueryKind kind) {
  switch (kind) {
    case QueryKind::SelfNaive: return "self_intersections_naive";
    case QueryKind::SelfBvh: return "self_intersections_bvh";
    case QueryKind::Bvh: return "closest_point_bvh";
    default: return "closest_point_on_mesh";
  }
}

}  // namespace

Verdict run_and_judge_speedup(const TestCase& test, const fs::path& runner,
                              const std::string& track, const fs::path& folder, const Mesh& input) {
  const QuerySpec& spec = query_spec(test);
  QueriesTask naive{spec.make_queries(input, test.seed)};
  QueriesTask bvh{{{QueryKind::BuildBvh}}};
  for (std::size_t k = 0; k < kBvhQueriesPerNaive; ++k) {
    for (const QueryItem& q : naive.queries) {
      QueryItem item = q;
      item.kind = through_bvh(q.kind);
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
  const QueryKind naive_kind = naive.queries.front().kind;
  return {false, "too slow",
          std::string(function_of(through_bvh(naive_kind))) + " was " + number(ratio) +
              " times as fast as " + function_of(naive_kind) + " per query, expected at least " +
              number(spec.min_speedup) +
              " (CPU time measured by the judge: " + std::to_string(naive.queries.size()) +
              " naive queries " + seconds(cost[0] * static_cast<double>(naive.queries.size())) +
              ", " + std::to_string(bvh.queries.size() - 1) + " BVH queries with the build " +
              seconds(cost[1] * static_cast<double>(bvh.queries.size() - 1)) + ")"};
}

}  // namespace dgp::grader
