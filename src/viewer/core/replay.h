#pragma once
// A failed graded test in the viewer: `dgp replay TEST-ID --view` writes the test's task
// (grader/parts/a1_local_ops.h: its operations, addressed by position) and a scene whose "replay"
// key names it. The viewer runs the test's own operations through Ops, one iteration
// marker before each, then stops just before the failing one with its element selected.

#include <cstddef>
#include <string>

#include "grader/parts/a1_local_ops.h"
#include "viewer/core/algorithms.h"
#include "viewer/core/session.h"

namespace dgp::viewer {

// An algorithm that runs task.operations in order as the grader's runner does (each found
// by position, checked when the run is), "iteration K" before operation K. It stops at
// the first operation that throws, is not implemented, breaks an invariant (as Ops
// reports it) or cannot be found. The algorithm lives as long as the
// program (a run keeps a pointer to it) [O(1); its run O(operations * V)].
const Algorithm& replay_algorithm(const grader::Task& task);

// Moves `session` to just before operation `number` (from 1) of its replay run and selects
// the element that operation addresses (its edge, or the face left of its halfedge).
// False, with the session unmoved, when the run has no such operation [O(steps + V)].
bool stop_before_operation(Session& session, const grader::Task& task, std::size_t number);

}  // namespace dgp::viewer
