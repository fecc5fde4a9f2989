#include "grader/runner_ops.h"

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

// The result of one call, whatever its element type.
template <class Handle>
Outcome returned(const Mesh& mesh, const std::optional<Handle>& result) {
  Outcome outcome;
  if (!result) {
    outcome.status = OutcomeStatus::Refused;
    return outcome;
  }
  if (result->mesh() != &mesh) {
    outcome.status = OutcomeStatus::Stopped;
    outcome.message = "returned a null handle or a handle of another mesh";
    return outcome;
  }
  outcome.element = ReturnedElement{Handle::kind, result->index(),
                                    element_positions(mesh, Handle::kind, result->index())};
  return outcome;
}

// Checks what Ops checks, for the operations Ops does not dispatch: a refusal left the
// mesh unchanged, and a returned result is valid. "" when all is well.
std::string check_direct(const Mesh& before, const Mesh& after, const Outcome& outcome,
                         const std::string& call) {
  if (outcome.status == OutcomeStatus::Refused) {
    const std::string difference = first_raw_difference(before, after);
    if (!difference.empty()) return call + " refused but changed the mesh: " + difference;
    return "";
  }
  const ValidationReport report = validate(after);
  if (report.ok()) return "";
  return call + " broke " + report.violations.front().to_string();
}

template <class Function, class Handle>
Outcome call_direct(Mesh& mesh, Function* function, Handle target, bool checked,
                    const std::string& call) {
  std::optional<Mesh> before = checked ? std::optional<Mesh>(mesh) : std::nullopt;
  Outcome outcome = returned(mesh, function(mesh, target));
  if (before && outcome.status != OutcomeStatus::Stopped) {
    if (std::string broken = check_direct(*before, mesh, outcome, call); !broken.empty()) {
      outcome = Outcome{OutcomeStatus::Stopped, std::nullopt, broken,
                        OpsStopped::Reason::InvariantBroken};
    }
  }
  return outcome;
}

void move_ring(Mesh& mesh, Index f, const glm::dvec3& offset) {
  if (offset == glm::dvec3(0.0)) return;
  for (Vertex v : mesh.face(f).vertices()) v.set_position(v.position() + offset);
}

Outcome dispatch(Ops& ops, const Track& track, Mesh& mesh, const OperationSpec& op, Index h,
                 const std::string& call, bool checked) {
  const Edge e = mesh.halfedge(h).edge();
  const Face f = mesh.halfedge(h).face();
  switch (op.op) {
    case OpKind::Flip: return returned(mesh, ops.flip(e));
    case OpKind::Split: return returned(mesh, ops.split(e));
    case OpKind::Collapse: return returned(mesh, ops.collapse(e));
    case OpKind::Triangulate: return returned(mesh, ops.triangulate(f));
    case OpKind::CollapseFace: return call_direct(mesh, track.collapse_face, f, checked, call);
    case OpKind::Dissolve: return call_direct(mesh, track.dissolve_edge, e, checked, call);
    case OpKind::Extrude: {
      Outcome outcome = call_direct(mesh, track.extrude_face, f, checked, call);
      if (outcome.element) {
        move_ring(mesh, outcome.element->index, op.offset);
        outcome.element->positions =
            element_positions(mesh, ElementKind::Face, outcome.element->index);
      }
      return outcome;
    }
  }
  return {OutcomeStatus::Stopped, std::nullopt, "unknown operation"};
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
    if (stored == h0 || stored == h1) mesh.restore_vertex(v, swapped(stored), mesh.vertex_position(v));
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

Outcome run_operation(Ops& ops, const Track& track, Mesh& mesh, const OperationSpec& op,
                      double locate_tolerance, bool checked, std::size_t number) {
  const std::string call = "op #" + std::to_string(number) + " " + function_name(op.op);
  try {
    std::string why;
    const std::optional<Index> h = address_operation(mesh, op, locate_tolerance, why);
    if (!h) return stopped("cannot " + describe(op) + ": " + why);
    return dispatch(ops, track, mesh, op, *h, call, checked);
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
