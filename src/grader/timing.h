#pragma once
// Tests that judge time (issue 10 §1, §4). The judge times each runner from outside, by
// the CPU time wait4 reports for it; nothing the runner says about time is trusted. The
// framework's own work (start-up, reading the mesh, writing the result) is measured by a
// run with nothing to do and taken off.

#include <filesystem>
#include <string>

#include "grader/catalog.h"
#include "grader/judge.h"
#include "grader/protocol.h"

namespace dgp::grader {

// A6 speed-up: `test`'s naive queries and as many BVH queries (the BVH built once per
// run) in separate runs of `runner` in subfolders of `folder` (which holds input.obj),
// each checked like any query test; then naive over BVH CPU time per query must be at
// least the test's min_speedup.
Verdict run_and_judge_speedup(const TestCase& test, const std::filesystem::path& runner,
                              const std::string& track, const std::filesystem::path& folder,
                              const Mesh& input);

// A1 cost: `task` (already run and judged correct in `folder`, in `your_cpu` CPU seconds)
// run again by the reference's runner; yours must cost at most the test's cost_factor times the
// reference's operations, beyond the framework's own work. The reference's time is the best
// of two runs; so over budget, yours is run twice more by `your_runner` and its best counts.
Verdict judge_cost(const TestCase& test, const Task& task, const std::filesystem::path& folder,
                   double your_cpu, const std::filesystem::path& your_runner,
                   std::size_t your_result_bytes);

}  // namespace dgp::grader
