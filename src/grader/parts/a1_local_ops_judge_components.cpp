// The mesh half of the judge for tests whose copies sit side by side (catalog_rounds.cpp):
// each component of the expected mesh is compared with the component of yours found at
// the same place, anchored at the element returned by the operation run there.

#include <numeric>

#include "grader/parts/a1_local_ops_judge.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "mesh/builder.h"
#include "mesh/compare.h"
#include "mesh/geometry.h"
#include "mesh/soup.h"
#include "mesh/validate.h"

namespace dgp::grader {
namespace {

Index root(std::vector<Index>& parent, Index v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// A point that identifies where operation k ran: its returned element, else its edge.
glm::dvec3 site(const Outcome& outcome, const OperationSpec& op) {
  if (outcome.element && !outcome.element->positions.empty())
    return outcome.element->positions.front();
  return op.from;
}

// Your halfedges around the element your operation returned, found by its positions.
std::vector<Halfedge> candidates(const Mesh& mesh, const ReturnedElement& element,
                                 double tolerance) {
  std::vector<Halfedge> found;
  if (element.positions.empty()) return found;
  if (element.kind == ElementKind::Vertex) {
    const std::optional<Index> v = locate_vertex(mesh, element.positions[0], tolerance);
    if (v && !mesh.vertex(*v).is_isolated())
      for (Halfedge h : mesh.vertex(*v).outgoing()) found.push_back(h);
    return found;
  }
  if (element.positions.size() < 2) return found;
  std::string why;
  const std::optional<Index> h =
      locate_halfedge(mesh, element.positions[0], element.positions[1], tolerance, why);
  if (!h) return found;
  const Halfedge g = mesh.halfedge(*h);
  if (element.kind == ElementKind::Edge) return {g, g.twin()};
  if (g.is_boundary()) return found;
  for (Halfedge k : g.face().halfedges()) found.push_back(k);
  return found;
}

bool holds_point(const Mesh& mesh, const glm::dvec3& p, double tolerance) {
  return locate_vertex(mesh, p, tolerance).has_value();
}

Verdict compare_component(const TestCase& test, const Mesh& yours, const Mesh& expected,
                          const Outcome* your_outcome, const Outcome* expected_outcome,
                          const std::string& where, double tolerance) {
  auto differs = [&](const std::string& what) {
    return Verdict{false, "mesh differs", where + ": " + what};
  };
  if (yours.n_vertices() != expected.n_vertices() || yours.n_edges() != expected.n_edges() ||
      yours.n_faces() != expected.n_faces())
    return differs(
        "your copy has " + std::to_string(yours.n_vertices()) + " vertices, " +
        std::to_string(yours.n_edges()) + " edges and " + std::to_string(yours.n_faces()) +
        " faces; the reference's has " + std::to_string(expected.n_vertices()) + ", " +
        std::to_string(expected.n_edges()) + " and " + std::to_string(expected.n_faces()));
  std::vector<Halfedge> mine;
  Halfedge anchor;
  if (your_outcome && expected_outcome && your_outcome->element && expected_outcome->element) {
    const std::vector<Halfedge> theirs =
        candidates(expected, *expected_outcome->element, tolerance);
    if (!theirs.empty()) anchor = theirs.front();
    mine = candidates(yours, *your_outcome->element, tolerance);
    if (expected_outcome->element->kind == ElementKind::Vertex && !theirs.empty())
      anchor = expected.vertex(theirs.front().vertex().index()).halfedge();
  }
  if (anchor.is_null() || mine.empty()) {
    anchor = *expected.halfedges().begin();
    std::string why;
    mine.clear();
    if (auto h = locate_halfedge(yours, anchor.vertex().position(), anchor.tip().position(),
                                 tolerance, why))
      mine.push_back(yours.halfedge(*h));
  }
  if (mine.empty()) return differs("the element your function returned is not in your mesh");
  CompareOptions options;
  options.tolerance = test.position_tolerance;
  options.relative = true;
  std::optional<CompareResult> best;
  for (Halfedge candidate : mine) {
    CompareResult result = compare_meshes(yours, candidate, expected, anchor, options);
    if (result.equal) return {true, "passed", ""};
    if (!best || result.matched_halfedges > best->matched_halfedges) best = std::move(result);
  }
  return differs(best->mismatch);
}

}  // namespace

std::vector<Mesh> components(const Mesh& mesh) {
  const PolygonSoup soup = to_soup(mesh);
  std::vector<Index> parent(soup.positions.size());
  std::iota(parent.begin(), parent.end(), Index(0));
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    for (Index v : face) parent[root(parent, v)] = root(parent, face[0]);
  }
  std::vector<Index> component_of(soup.positions.size(), kNoIndex);
  std::vector<PolygonSoup> parts;
  std::vector<std::vector<Index>> renumbered;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    Index& c = component_of[root(parent, face[0])];
    if (c == kNoIndex) {
      c = Index(parts.size());
      parts.emplace_back();
      renumbered.emplace_back(soup.positions.size(), kNoIndex);
    }
    std::vector<Index> corners;
    for (Index v : face) {
      if (renumbered[c][v] == kNoIndex) {
        renumbered[c][v] = Index(parts[c].positions.size());
        parts[c].positions.push_back(soup.positions[v]);
      }
      corners.push_back(renumbered[c][v]);
    }
    parts[c].add_face(std::span(corners.data(), corners.size()));
  }
  std::vector<Mesh> meshes;
  for (const PolygonSoup& part : parts) meshes.push_back(mesh_from_soup(part));
  return meshes;
}

Verdict judge_components(const TestCase& test, const Mesh& your_mesh, const Mesh& expected_mesh,
                         const std::vector<Outcome>& yours, const std::vector<Outcome>& expected,
                         const std::vector<OperationSpec>& operations) {
  const std::vector<Mesh> mine = components(your_mesh), theirs = components(expected_mesh);
  if (mine.size() != theirs.size())
    return {false, "mesh differs",
            "your mesh has " + std::to_string(mine.size()) + " connected parts; the reference's " +
                std::to_string(theirs.size())};
  const double tolerance = 1e-7 * std::max(bounding_box(expected_mesh).diagonal(), 1e-300);
  for (const Mesh& part : theirs) {
    std::size_t k = 0;
    while (k < expected.size() && !holds_point(part, site(expected[k], operations[k]), tolerance))
      ++k;
    const bool ran_here = k < expected.size() && k < yours.size();
    const std::string where =
        ran_here ? "operation #" + std::to_string(k + 1) + " (" + describe(operations[k]) + ")"
                 : "a part no operation touched";
    const glm::dvec3 probe = part.vertex_position(0);
    const Mesh* match = nullptr;
    for (const Mesh& candidate : mine)
      if (holds_point(candidate, probe, tolerance)) match = &candidate;
    if (!match)
      return {false, "mesh differs", where + ": your mesh has no part where the reference's is"};
    Verdict verdict = compare_component(test, *match, part, ran_here ? &yours[k] : nullptr,
                                        ran_here ? &expected[k] : nullptr, where, tolerance);
    if (!verdict.passed) return verdict;
  }
  return {true, "passed", ""};
}

}  // namespace dgp::grader
