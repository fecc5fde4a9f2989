// The mesh half of the judge: validity, counts, then isomorphism anchored at the returned
// element. A student may legitimately choose another v.halfedge() or f.halfedge() than the
// reference, so every halfedge around the returned element is tried as the anchor.

#include <optional>

#include "grader/parts/a1_local_ops_judge.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "mesh/compare.h"
#include "mesh/geometry.h"
#include "mesh/validate.h"

namespace dgp::grader {
namespace {

bool is_live(const Mesh& mesh, ElementKind kind, Index i) {
  return i < mesh.slots(kind) && !mesh.is_erased(kind, i);
}

// Your halfedges around your returned element (bounded walks: the mesh is valid here).
std::vector<Halfedge> your_candidates(const Mesh& mesh, const ReturnedElement& element) {
  std::vector<Halfedge> candidates;
  if (!is_live(mesh, element.kind, element.index)) return candidates;
  if (element.kind == ElementKind::Vertex) {
    const Vertex v = mesh.vertex(element.index);
    if (!v.is_isolated())
      for (Halfedge h : v.outgoing()) candidates.push_back(h);
  } else if (element.kind == ElementKind::Edge) {
    const Halfedge h = mesh.edge(element.index).halfedge();
    candidates = {h, h.twin()};
  } else {
    for (Halfedge h : mesh.face(element.index).halfedges()) candidates.push_back(h);
  }
  return candidates;
}

// The expected mesh's halfedge matching the reference's returned element, by position.
std::optional<Index> expected_anchor(const Mesh& mesh, const ReturnedElement& element,
                                     double tolerance) {
  if (element.positions.empty()) return std::nullopt;
  if (element.kind == ElementKind::Vertex) {
    const std::optional<Index> v = locate_vertex(mesh, element.positions[0], tolerance);
    if (!v || mesh.vertex(*v).is_isolated()) return std::nullopt;
    return mesh.vertex(*v).halfedge().index();
  }
  if (element.positions.size() < 2) return std::nullopt;
  std::string why;
  return locate_halfedge(mesh, element.positions[0], element.positions[1], tolerance, why);
}

struct Anchors {
  std::vector<Halfedge> yours;
  Halfedge expected;
};

Anchors choose_anchors(const Mesh& yours, const Mesh& expected, const Outcome* your_last,
                       const Outcome* expected_last, double tolerance) {
  Anchors anchors;
  if (your_last && expected_last && your_last->element && expected_last->element) {
    if (auto h = expected_anchor(expected, *expected_last->element, tolerance)) {
      anchors.expected = expected.halfedge(*h);
      anchors.yours = your_candidates(yours, *your_last->element);
      return anchors;
    }
  }
  // No returned element (a refusal): anchor at the same place, found by position.
  for (Halfedge h : expected.halfedges()) {
    std::string why;
    if (auto mine =
            locate_halfedge(yours, h.vertex().position(), h.tip().position(), tolerance, why))
      anchors.yours = {yours.halfedge(*mine)};
    anchors.expected = h;
    break;
  }
  return anchors;
}

}  // namespace

Verdict judge_mesh(const TestCase& test, const Mesh& your_mesh, const Mesh& expected_mesh,
                   const Outcome* your_last, const Outcome* expected_last) {
  if (std::optional<Verdict> problem = whole_mesh_problem(your_mesh, expected_mesh))
    return *problem;
  if (expected_mesh.n_edges() == 0) return {true, "passed", ""};
  const double diagonal = std::max(bounding_box(expected_mesh).diagonal(), 1e-300);
  const Anchors anchors =
      choose_anchors(your_mesh, expected_mesh, your_last, expected_last, 1e-7 * diagonal);
  if (anchors.yours.empty())
    return {false, "mesh differs", "the element your function returned is not in your final mesh"};
  CompareOptions options;
  options.tolerance = test.position_tolerance;
  options.relative = true;
  std::optional<CompareResult> best;
  for (Halfedge candidate : anchors.yours) {
    CompareResult result =
        compare_meshes(your_mesh, candidate, expected_mesh, anchors.expected, options);
    if (result.equal) return {true, "passed", ""};
    if (!best || result.matched_halfedges > best->matched_halfedges) best = std::move(result);
  }
  return {false, "mesh differs", best->mismatch};
}

}  // namespace dgp::grader
