#pragma once
// The trusted judge of local-operation tests: it compares what the runner reports (and the
// mesh rebuilt from its raw dump) with the expected results. Nothing the runner printed is
// taken as a verdict; only its outcomes and its mesh are compared.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/parts/a1_local_ops.h"
#include "grader/parts/a6_queries.h"
#include "grader/protocol.h"

namespace dgp::grader {

struct Verdict {
  bool passed = false;
  std::string reason;   // one phrase for the table: "passed", "mesh differs", ...
  std::string details;  // what differs, in plain words (a few lines)
};

// A message from the runner (the student's exception text, or the stub's) for a verdict's
// details: its first line as it is, each further line on a line of its own after "  | ",
// so no line of it can pass for one of the grader's [O(n)].
std::string student_message(std::string_view message);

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

// Your mesh is invalid, or its element counts differ from the expected mesh's.
std::optional<Verdict> whole_mesh_problem(const Mesh& your_mesh, const Mesh& expected_mesh);

// The mesh part when the expected mesh has several connected components (handle-choice
// rounds, one operation per copy): the same checks per component, each anchored at the
// outcome of the operation inside it; components are paired by position [O(C (V + H + F))].
Verdict judge_components(const TestCase& test, const Mesh& your_mesh, const Mesh& expected_mesh,
                         const std::vector<Outcome>& yours, const std::vector<Outcome>& expected,
                         const std::vector<OperationSpec>& operations);

// The connected components of a valid mesh, each rebuilt as a mesh of its own.
std::vector<Mesh> components(const Mesh& mesh);

// A6: each answer against the framework's own queries (src/query), in order, stopping at the
// first wrong one: closest points by distance within 1e-9 of the relevant bounding-box
// diagonal and lying on the face returned; ray hits equal but where the framework flags a
// hit as near an edge; the BVH by bvh_problems() [O(items log F + F)].
Verdict judge_queries(const TestCase& test, const Mesh& input, const std::vector<QueryItem>& items,
                      const QueriesResult& yours);

// Every problem of `bvh` as a BVH of `mesh` (empty: valid in the sense of handout A6 §4):
// each node reached once from the root, boxes inside their parent's and holding their
// leaves' corners, leaves of 1 to 8 faces, every face in exactly one leaf [O(nodes + F)].
std::vector<std::string> bvh_problems(const Mesh& mesh, const ReportedBvh& bvh);

}  // namespace dgp::grader
