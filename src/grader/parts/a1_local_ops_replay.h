#pragma once
// Part A1's `dgp replay` (PartGrader::replay), and where a failed local-operations test
// first went wrong: the operation to stop before, in the viewer and in the mesh it writes.

#include <cstddef>
#include <functional>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/part.h"
#include "grader/protocol.h"

namespace dgp::grader {

// The operation (from 0) where `result` (task run on the input) first went wrong: the
// first outcome that failed or differs from expected's; else, with the reference linked,
// the first operation after which the task's track leaves another mesh than the
// reference (a binary search over prefixes: a mesh that went wrong stays wrong); else the
// last operation [O(outcomes), or O(log n) runs of the task].
std::size_t failing_operation(const TestCase& test, const Task& task, const Mesh& input,
                              const Expected& expected, const LocalOpsResult& result);

// The same with the mesh comparison given: differs_after(k) tells whether the meshes after
// operations 0..k differ; it is called O(log n) times, only when every outcome agrees.
std::size_t failing_operation(const Expected& expected, const LocalOpsResult& result,
                              const std::function<bool(std::size_t)>& differs_after);

// Whether the meshes after operations 0..k of `task`, run on the task's track and on the
// reference, differ as the judge compares meshes [O(k * V) plus the comparison].
bool meshes_differ_after(const TestCase& test, const Task& task, const Mesh& input, std::size_t k);

// The test's operations run by context.track in this process and judged like the grader;
// a failed test also writes DIR/ID.before.obj (the mesh before the failing operation) and
// DIR/ID.view.json, the scene that replays the operations up to there (its view_path).
ReplayVerdict replay_local_ops(const TestCase& test, const Mesh& input,
                               const ReplayContext& context);

}  // namespace dgp::grader
