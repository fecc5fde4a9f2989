#pragma once
// Part A1's judge (a1_local_ops_judge*.cpp): the outcomes, then the mesh, against the
// reference's expected results.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/parts/a1_local_ops.h"

namespace dgp::grader {

// Outcomes first (operation by operation, stopping at the first divergence), then the
// mesh: validate() on the rebuilt mesh, unchanged records after a lone refusal, then
// isomorphism anchored at the returned element and positions within the test's tolerance
// [O(operations + V + H + F) per anchor tried].
Verdict judge_local_ops(const TestCase& test, const Mesh& input, const Expected& expected,
                        const LocalOpsResult& yours, const Mesh& your_mesh);

// The mesh part alone: your_mesh must be valid and equal expected.mesh up to renumbering,
// anchored at `last` (the last operation's outcome, when it returned an element).
Verdict judge_mesh(const TestCase& test, const Mesh& your_mesh, const Mesh& expected_mesh,
                   const Outcome* your_last, const Outcome* expected_last);

// The mesh part when the expected mesh has several connected components (handle-choice
// rounds, one operation per copy): the same checks per component, each anchored at the
// outcome of the operation inside it; components are paired by position [O(C (V + H + F))].
Verdict judge_components(const TestCase& test, const Mesh& your_mesh, const Mesh& expected_mesh,
                         const std::vector<Outcome>& yours, const std::vector<Outcome>& expected,
                         const std::vector<OperationSpec>& operations);

// The connected components of a valid mesh, each rebuilt as a mesh of its own.
std::vector<Mesh> components(const Mesh& mesh);

// Cost (parts/a1_local_ops_cost.cpp): `task` (already run and judged correct in `folder`,
// in `your_cpu` CPU seconds) run again by the reference's runner; yours must cost at most
// the test's cost_factor times the reference's operations, beyond the framework's own
// work. The reference's time is the best of two runs; so over budget, yours is run twice
// more by `your_runner` and its best counts.
Verdict judge_cost(const TestCase& test, const Task& task, const std::filesystem::path& folder,
                   double your_cpu, const std::filesystem::path& your_runner,
                   std::size_t your_result_bytes);

}  // namespace dgp::grader
