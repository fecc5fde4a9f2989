#include "grader/parts/a1_local_ops_run_operation.h"

#include <exception>
#include <sstream>

#include "grader/raw_dump.h"
#include "mesh/validate.h"

namespace dgp::grader {
namespace {

constexpr int kMaxWalk = 100000;  // a broken fan or loop never makes the walk hang

bool is_live_vertex(const Mesh& mesh, Index v) {
  return v < mesh.vertex_slots() && mesh.vertex_halfedge(v) != kErased;
}

bool in_range(const Mesh& mesh, Index h) { return h < mesh.halfedge_slots(); }

std::string point(const glm::dvec3& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return out.str();
}

// The live vertices of face f, walking raw records with bounds checks (the mesh may be
// broken): at most 1000.
std::vector<Index> face_corners(const Mesh& mesh, Index f) {
  std::vector<Index> corners;
  if (f >= mesh.face_slots() || mesh.face_halfedge(f) == kErased) return corners;
  const Index start = mesh.face_halfedge(f);
  Index h = start;
  for (int steps = 0; in_range(mesh, h) && steps < 1000; ++steps) {
    if (is_live_vertex(mesh, mesh.halfedge_record(h).vertex))
      corners.push_back(mesh.halfedge_record(h).vertex);
    h = mesh.halfedge_record(h).next;
    if (h == start) break;
  }
  return corners;
}

Outcome dispatch(Ops& ops, Mesh& mesh, const OperationSpec& op, Index h) {
  const std::optional<ElementRef> result = apply_operation(ops, op, h);
  Outcome outcome;
  if (!result) {
    outcome.status = OutcomeStatus::Refused;
    return outcome;
  }
  outcome.element = ReturnedElement{result->kind, result->index,
                                    element_positions(mesh, result->kind, result->index)};
  return outcome;
}

// Swaps the two halfedges of edge e (records 2e and 2e+1) and every link to them, so that
// e.halfedge() runs the other way; the mesh stays the same up to renumbering.
void swap_orientation(Mesh& mesh, Index e) {
  const Index h0 = 2 * e, h1 = h0 + 1;
  auto swapped = [&](Index x) { return x == h0 ? h1 : x == h1 ? h0 : x; };
  auto relinked = [&](HalfedgeRecord r) {
    r.next = swapped(r.next), r.prev = swapped(r.prev);
    return r;
  };
  const HalfedgeRecord r0 = mesh.halfedge_record(h0), r1 = mesh.halfedge_record(h1);
  std::vector<std::pair<Index, HalfedgeRecord>> neighbours;
  for (Index q : {r0.next, r0.prev, r1.next, r1.prev}) {
    bool seen = q == h0 || q == h1;
    for (const auto& [index, record] : neighbours) seen = seen || index == q;
    if (!seen) neighbours.push_back({q, relinked(mesh.halfedge_record(q))});
  }
  mesh.restore_halfedge(h0, relinked(r1));
  mesh.restore_halfedge(h1, relinked(r0));
  for (const auto& [index, record] : neighbours) mesh.restore_halfedge(index, record);
  for (Index v : {r0.vertex, r1.vertex}) {
    const Index stored = mesh.vertex_halfedge(v);
    if (stored == h0 || stored == h1)
      mesh.restore_vertex(v, swapped(stored), mesh.vertex_position(v));
  }
  for (Index f : {r0.face, r1.face}) {
    if (f == kNoIndex) continue;
    const Index stored = mesh.face_halfedge(f);
    if (stored == h0 || stored == h1) mesh.restore_face(f, swapped(stored));
  }
}

// Makes each chosen halfedge the stored one of its owner; "" or why it cannot.
std::string apply_handles(Mesh& mesh, const std::vector<HandleChoice>& handles, double tolerance) {
  for (const HandleChoice& choice : handles) {
    std::string why;
    const std::optional<Index> h = locate_halfedge(mesh, choice.from, choice.to, tolerance, why);
    if (!h) return "cannot choose a handle: " + why;
    const Halfedge halfedge = mesh.halfedge(*h);
    if (choice.kind == ElementKind::Vertex) {
      if (halfedge.vertex().is_boundary() && !halfedge.is_boundary())
        return "cannot choose a handle: a boundary vertex keeps its boundary halfedge";
      halfedge.vertex().set_halfedge(halfedge);
    } else if (choice.kind == ElementKind::Face) {
      if (halfedge.is_boundary()) return "cannot choose a handle: that halfedge has no face";
      halfedge.face().set_halfedge(halfedge);
    } else if (halfedge.edge().halfedge() != halfedge) {
      swap_orientation(mesh, halfedge.edge().index());
    }
  }
  return "";
}

Outcome stopped(std::string message) {
  return {OutcomeStatus::Stopped, std::nullopt, std::move(message)};
}

}  // namespace

std::optional<ElementRef> apply_operation(Ops& ops, const OperationSpec& op, Index h) {
  Mesh& mesh = ops.mesh();
  const Halfedge x = mesh.halfedge(h);
  const ElementRef target = takes_face(op.op) ? ElementRef{ElementKind::Face, x.face().index()}
                                              : ElementRef{ElementKind::Edge, x.edge().index()};
  const std::optional<ElementRef> result = ops.apply(op.op->name, target);
  if (result && result->kind == ElementKind::Face && op.offset != glm::dvec3(0.0)) {
    for (Index v : face_corners(mesh, result->index))
      ops.move(mesh.vertex(v), mesh.vertex_position(v) + op.offset);
  }
  return result;
}

std::optional<Index> locate_vertex(const Mesh& mesh, const glm::dvec3& p, double tolerance) {
  // Plain arithmetic on the raw array: this scan dominates long sequences in Debug builds.
  std::optional<Index> best;
  double best_distance = tolerance * tolerance;
  const std::vector<glm::dvec3>& positions = mesh.positions();
  const double px = p.x, py = p.y, pz = p.z;
  const std::size_t n = positions.size();
  const glm::dvec3* data = positions.data();
  for (std::size_t v = 0; v < n; ++v) {
    const double dx = data[v].x - px, dy = data[v].y - py, dz = data[v].z - pz;
    const double distance = dx * dx + dy * dy + dz * dz;
    if (distance <= best_distance && is_live_vertex(mesh, Index(v)))
      best = Index(v), best_distance = distance;
  }
  return best;
}

std::optional<Index> locate_halfedge(const Mesh& mesh, const glm::dvec3& from, const glm::dvec3& to,
                                     double tolerance, std::string& why) {
  const std::optional<Index> a = locate_vertex(mesh, from, tolerance);
  const std::optional<Index> b = locate_vertex(mesh, to, tolerance);
  if (!a || !b) {
    why = "your mesh has no vertex at " + point(a ? to : from);
    return std::nullopt;
  }
  const Index start = mesh.vertex_halfedge(*a);
  Index h = start;
  for (int steps = 0; in_range(mesh, h) && steps < kMaxWalk; ++steps) {
    const Index twin = h ^ 1;
    if (mesh.halfedge_record(twin).vertex == *b) return h;
    h = mesh.halfedge_record(twin).next;  // clockwise to the next outgoing halfedge
    if (h == start) break;
  }
  why = "in your mesh no edge joins v" + std::to_string(*a) + " at " + point(from) + " and v" +
        std::to_string(*b) + " at " + point(to);
  return std::nullopt;
}

std::vector<glm::dvec3> element_positions(const Mesh& mesh, ElementKind kind, Index index) {
  std::vector<glm::dvec3> positions;
  auto add = [&](Index v) {
    if (is_live_vertex(mesh, v)) positions.push_back(mesh.vertex_position(v));
  };
  if (kind == ElementKind::Vertex && is_live_vertex(mesh, index)) add(index);
  if (kind == ElementKind::Edge && index < mesh.edge_slots() &&
      mesh.halfedge_record(2 * index).vertex != kErased) {
    add(mesh.halfedge_record(2 * index).vertex);
    add(mesh.halfedge_record(2 * index + 1).vertex);
  }
  if (kind == ElementKind::Face && index < mesh.face_slots()) {
    const Index start = mesh.face_halfedge(index);
    Index h = start;
    for (int steps = 0; in_range(mesh, h) && steps < 1000; ++steps) {
      add(mesh.halfedge_record(h).vertex);
      h = mesh.halfedge_record(h).next;
      if (h == start) break;
    }
  }
  return positions;
}

std::optional<Index> address_operation(Mesh& mesh, const OperationSpec& op, double tolerance,
                                       std::string& why) {
  if (why = apply_handles(mesh, op.handles, tolerance); !why.empty()) return std::nullopt;
  const std::optional<Index> h = locate_halfedge(mesh, op.from, op.to, tolerance, why);
  if (!h || !takes_face(op.op)) return h;
  const Index f = mesh.halfedge_record(*h).face;
  if (f == kNoIndex) {
    why = "that halfedge is on the boundary";
    return std::nullopt;
  }
  if (f >= mesh.face_slots() || mesh.face_halfedge(f) == kErased) {
    why = "that halfedge's face is out of range or erased";
    return std::nullopt;
  }
  if (mesh.face_halfedge(f) != *h) mesh.face(f).set_halfedge(mesh.halfedge(*h));
  return h;
}

Outcome run_operation(Ops& ops, Mesh& mesh, const OperationSpec& op, double locate_tolerance,
                      std::size_t number) {
  const std::string call = "op #" + std::to_string(number) + " " + std::string(op.op->name);
  try {
    std::string why;
    const std::optional<Index> h = address_operation(mesh, op, locate_tolerance, why);
    if (!h) return stopped("cannot " + describe(op) + ": " + why);
    return dispatch(ops, mesh, op, *h);
  } catch (const NotImplemented& error) {
    return {OutcomeStatus::NotImplemented, std::nullopt, error.what()};
  } catch (const OpsStopped& error) {
    Outcome outcome = stopped(error.what());
    outcome.stop_reason = error.reason();
    return outcome;
  } catch (const std::exception& error) {
    return {OutcomeStatus::Threw, std::nullopt, call + " threw: " + error.what()};
  } catch (...) {
    return {OutcomeStatus::Threw, std::nullopt,
            call + " threw something that is not a std::exception"};
  }
}

}  // namespace dgp::grader
