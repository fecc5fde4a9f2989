#pragma once
// Part A1, the local operations (handout A1): what its tests, tasks and results carry.
// A task asks for operations addressed by position; the result reports one outcome per
// operation run and the mesh they left (the framework's raw dump). The runner side is
// a1_local_ops_run.cpp, the judge a1_local_ops.cpp (judge.h), the tests
// a1_local_ops_catalog.cpp and reference/grading/a1_local_ops_hidden.cpp.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "grader/protocol.h"
#include "mesh/handles.h"

namespace dgp::grader {

struct TestCase;

// A local operation a task can ask for: an entry of the assignment table (functions.h),
// named in task.json by its short name ("flip", "collapse_face", as `dgp apply` names it).
using LocalOp = const FunctionInfo*;
// The local operation called `name` ("flip_edge" or "flip"). \throw InvalidInput naming
// the local operations, for anything else.
LocalOp local_op(std::string_view name);
bool takes_face(LocalOp op);  // its element is a face (triangulate, collapse_face, extrude)

// One operation. An edge operation runs on the edge joining the vertices at `from` and
// `to`; a face operation runs on the face left of the halfedge from -> to, which the runner
// first makes that face's halfedge (so triangulate's fan corner is the same on every
// track). Extrude then moves the new ring by `offset`, so no two vertices coincide.
// Before addressing the operation, the runner makes each listed halfedge (from -> to) the
// stored halfedge of its origin vertex, its face or its edge, so a test can choose which
// handles touch the operated element (catalog "handle choice" rounds).
struct HandleChoice {
  ElementKind kind = ElementKind::Vertex;  // Vertex, Face or Edge
  glm::dvec3 from{0.0};
  glm::dvec3 to{0.0};
  bool operator==(const HandleChoice&) const = default;
};

struct OperationSpec {
  LocalOp op = nullptr;
  glm::dvec3 from{0.0};
  glm::dvec3 to{0.0};
  glm::dvec3 offset{0.0};
  std::vector<HandleChoice> handles;  // applied first, in order
  bool operator==(const OperationSpec&) const = default;
};
// "split the edge between (0.5, 0, 0) and (1, 0.25, 0)"; "triangulate the face left of ...";
// with handle choices, "..., after making (0, 0, 0) -> (1, 0, 0) the halfedge of its vertex".
std::string describe(const OperationSpec& op);

// The element an operation returned, with the positions that identify it (a vertex's
// position, an edge's two endpoints, a face's corners), read when it was returned.
struct ReturnedElement {
  ElementKind kind = ElementKind::Vertex;
  Index index = kNoIndex;
  std::vector<glm::dvec3> positions;
  bool operator==(const ReturnedElement&) const = default;
};

struct Outcome {
  OutcomeStatus status = OutcomeStatus::Returned;
  std::optional<ReturnedElement> element;  // when Returned
  std::string message;                     // what threw, or why the runner stopped
  // Stopped by Ops (checked mode's invariant check, cancellation, the budget): which.
  std::optional<OpsStopped::Reason> stop_reason = std::nullopt;
  bool operator==(const Outcome&) const = default;
};
const char* to_string(OpsStopped::Reason reason);  // "invariant_broken", ...

// Operations drawn at random: at each step a live edge (or face) of the current mesh,
// uniformly, with an operation drawn from `mix` by weight. The judge draws them while
// running the reference, so later operations address elements that exist by then.
struct RandomSequence {
  std::vector<std::pair<LocalOp, double>> mix;  // operation, weight
  std::size_t count = 0;                        // 0: the test's operations are fixed
};

// What an A1 test holds beside the framework's TestCase fields.
struct LocalOpsSpec {
  LocalOp op = nullptr;  // the operation graded
  // Fixed operations chosen on the input (unused when `random.count` > 0).
  std::function<std::vector<OperationSpec>(const Mesh& input, std::uint64_t seed)> make_operations;
  RandomSequence random;
  // A1 cost, when > 0: the operations' CPU time at most this many times the reference's,
  // both measured by the judge (timing.h). Needs the reference's runner.
  double cost_factor = 0;
};
inline constexpr std::string_view kLocalOpsPart = "a1_local_ops";
// The A1 part of `test`. \throw InvalidInput when the test belongs to another part.
LocalOpsSpec& local_ops_spec(TestCase& test);
const LocalOpsSpec& local_ops_spec(const TestCase& test);
bool is_local_ops_test(const TestCase& test);
// A TestCase of part A1 with `spec`.
TestCase local_ops_test(LocalOpsSpec spec);

// The task's payload: the operations, and the absolute distance within which the runner
// finds a vertex by position.
struct LocalOpsTask {
  double locate_tolerance = 1e-9;
  std::vector<OperationSpec> operations;
  bool operator==(const LocalOpsTask&) const = default;
};
// The result's payload: outcomes in order; the runner stops after the first outcome that
// is neither Returned nor Refused.
struct LocalOpsResult {
  std::vector<Outcome> outcomes;
  bool operator==(const LocalOpsResult&) const = default;
};

void set_local_ops_task(Task& task, const LocalOpsTask& payload);
// \throw InvalidInput naming the bad field.
LocalOpsTask local_ops_task(const Task& task);
void set_local_ops_result(RunResult& result, const LocalOpsResult& payload);
// Reads the untrusted payload: at most `max_outcomes` outcomes, messages truncated, every
// field type-checked; a result the runner stopped before running anything reads as one
// Stopped outcome. \throw IOError naming `name` ("garbled result: ...").
LocalOpsResult local_ops_result(const RunResult& result, std::size_t max_outcomes,
                                const std::string& name = "the runner's result");

// The runner's side: runs the operations in order on `mesh`, through an Ops on the
// `local_ops` track (checked when task.checked). Stops after the first operation that
// threw, is not implemented, broke an invariant, or whose edge cannot be found. Never
// throws for what the track's functions do [O(operations * V)].
LocalOpsResult run_local_ops(const Task& task, const LocalOpsTask& payload, const Track& local_ops,
                             Mesh& mesh);
// The absolute distance within which the runner finds a vertex by position: 1e-7 of the
// input's bounding-box diagonal.
double locate_tolerance(const Mesh& input);
// An A1 task for `test` on `track` (expected.h make_task), with the given operations.
Task make_task(const TestCase& test, const Mesh& input, std::vector<OperationSpec> operations,
               const std::string& track);

// An A1 task run in this process (execute_task), its result read back [O(run_local_ops)].
LocalOpsResult execute_local_ops(const Task& task, Mesh& mesh);
// `task` with only its first `count` operations.
Task first_operations(Task task, std::size_t count);

}  // namespace dgp::grader
