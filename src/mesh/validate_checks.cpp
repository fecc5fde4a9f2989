// The per-element checks shared by validate() and validate_local(). Each reads the raw
// records and checks every index before following it; walks stop on the first index that
// is not a live element of the orbit, and Brent's cycle detection ends a walk caught in a
// loop that misses its start, in time proportional to the loop (so validate_local stays
// local even on a broken mesh).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "mesh/validate_detail.h"

namespace dgp::detail {
namespace {
constexpr ElementKind kV = ElementKind::Vertex;
constexpr ElementKind kH = ElementKind::Halfedge;
constexpr ElementKind kE = ElementKind::Edge;
constexpr ElementKind kF = ElementKind::Face;
}  // namespace

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string ref_name(const Mesh& mesh, ElementKind kind, Index index) {
  std::string name = element_name(kind, index);
  if (index == kNoIndex || index == kErased) return name;
  if (index >= mesh.slots(kind)) return name + "(out of range)";
  if (mesh.is_erased(kind, index)) name += "(erased)";
  return name;
}

Checker::Checker(const Mesh& mesh, const ValidateOptions& options, ValidationReport& report,
                 bool is_local)
    : mesh_(mesh),
      options_(options),
      reporter_(report, options.max_violations),
      is_local_(is_local),
      n_halfedges_(mesh.halfedge_slots()),
      n_vertices_(mesh.vertex_slots()),
      n_faces_(mesh.face_slots()) {}

// --- halfedges ---

bool Checker::check_reference(ElementKind kind, Index index, const char* field, ElementKind target,
                              Index value) {
  const std::size_t n = mesh_.slots(target);
  if (value < n && !mesh_.is_erased(target, value)) return true;
  auto what = [&] { return std::string(field) + "(" + element_name(kind, index) + ")"; };
  if (value == kNoIndex) {
    reporter_.add(kind, index, Invariant::IndexRange, [&] { return what() + " is unset"; });
  } else if (value >= n) {
    reporter_.add(kind, index, Invariant::IndexRange, [&] {
      return what() + " = " + element_name(target, value) + " is out of range (" +
             std::to_string(n) + " " + kind_name(target) + " slots)";
    });
  } else {
    reporter_.add(kind, index, Invariant::ErasedReference, [&] {
      return what() + " = " + element_name(target, value) + " refers to an erased " +
             kind_name(target);
    });
  }
  return false;
}

void Checker::report_halfedge(Index h) {
  const HalfedgeRecord& r = record(h);
  if (record(h ^ 1).vertex == kErased) {
    reporter_.add(kH, h, Invariant::TwinErased, [&] {
      return element_name(kH, h) + " is live but its twin " + element_name(kH, h ^ 1) +
             " was erased (an edge is erased as a whole)";
    });
  }
  check_reference(kH, h, "next", kH, r.next);
  check_reference(kH, h, "prev", kH, r.prev);
  check_reference(kH, h, "vertex", kV, r.vertex);
  if (r.face != kNoIndex) check_reference(kH, h, "face", kF, r.face);
  check_next_prev(h, r);
  check_origin(h, r);
}

void Checker::check_next_prev(Index h, const HalfedgeRecord& r) {
  if (is_live_halfedge(r.next) && record(r.next).prev != h) {
    reporter_.add(kH, h, Invariant::NextPrev, [&] {
      return "next(" + element_name(kH, h) + ") = " + element_name(kH, r.next) + " but prev(" +
             element_name(kH, r.next) + ") = " + name(kH, record(r.next).prev);
    });
  }
  if (is_live_halfedge(r.prev) && record(r.prev).next != h) {
    reporter_.add(kH, h, Invariant::NextPrev, [&] {
      return "prev(" + element_name(kH, h) + ") = " + element_name(kH, r.prev) + " but next(" +
             element_name(kH, r.prev) + ") = " + name(kH, record(r.prev).next);
    });
  }
}

// Tip consistency, self-loops and the boundary links of one halfedge.
void Checker::check_origin(Index h, const HalfedgeRecord& r) {
  const Index t = h ^ 1;
  if (!is_live_halfedge(t)) return;
  const Index tip = record(t).vertex;
  if ((h & 1) == 0 && tip == r.vertex && tip < n_vertices_) {
    reporter_.add(kH, h, Invariant::HalfedgeOrigin, [&] {
      return element_name(kH, h) + " and its twin " + element_name(kH, t) + " both start at " +
             element_name(kV, tip) + " (an edge from a vertex to itself)";
    });
  }
  if (!is_live_halfedge(r.next)) return;
  const HalfedgeRecord& n = record(r.next);
  if (n.vertex != tip && tip < n_vertices_) {
    reporter_.add(kH, h, Invariant::HalfedgeOrigin, [&] {
      return "next(" + element_name(kH, h) + ") = " + element_name(kH, r.next) + " starts at " +
             name(kV, n.vertex) + " but " + element_name(kH, h) + " ends at " +
             element_name(kV, tip) + " (the origin of its twin " + element_name(kH, t) + ")";
    });
  }
  if (r.face != kNoIndex) return;
  if (n.face != kNoIndex) {
    reporter_.add(kH, h, Invariant::BoundaryLoop, [&] {
      return element_name(kH, h) + " is a boundary halfedge but next(" + element_name(kH, h) +
             ") = " + element_name(kH, r.next) + " lies in " + name(kF, n.face);
    });
  } else if ((h & 1) == 0 && r.next == t && record(t).next == h && record(t).face == kNoIndex) {
    reporter_.add(kH, h, Invariant::BoundaryLoop, [&] {
      return element_name(kH, h) + " and its twin " + element_name(kH, t) +
             " form a boundary loop of two (an edge without faces)";
    });
  }
}

// --- walks ---

void Checker::walk_fan_backward(Index v, Index start, Walk& walk) const {
  walk.halfedges.clear();
  LoopGuard guard{start};
  Index cur = start;
  for (std::size_t steps = 0; steps <= n_halfedges_; ++steps) {
    walk.halfedges.push_back(cur);
    const Index prev = record(cur).prev;
    if (!is_live_halfedge(prev) || !is_live_halfedge(prev ^ 1))
      return end_walk(walk, WalkEnd::Broken, cur);
    const Index next = prev ^ 1;
    if (next == start) return end_walk(walk, WalkEnd::Closed, start);
    if (record(next).vertex != v) return end_walk(walk, WalkEnd::Left, next);
    if (guard.revisits(next)) return end_walk(walk, WalkEnd::Looped, next);
    cur = next;
  }
  end_walk(walk, WalkEnd::Looped, cur);
}

bool Checker::has_fan_start(Index v) const {
  if (!is_live_vertex(v)) return false;
  const Index h = mesh_.vertex_halfedge(v);
  return is_live_halfedge(h) && record(h).vertex == v;
}

std::string Checker::why_open(const Walk& walk, bool is_fan) const {
  const Index at = walk.at;
  switch (walk.end) {
    case WalkEnd::Closed: return "it closes";
    case WalkEnd::Broken:
      if (!is_live_halfedge(at)) return "it reaches " + name(kH, at);
      return "next(" + element_name(kH, at) + ") = " + name(kH, record(at).next) +
             " is not a live halfedge";
    case WalkEnd::Left:
      if (is_fan)
        return "it reaches " + element_name(kH, at) + ", which starts at " +
               name(kV, record(at).vertex);
      return "it reaches " + element_name(kH, at) + ", which lies in " + name(kF, record(at).face);
    case WalkEnd::Looped:
      return "it runs into a loop at " + element_name(kH, at) + " that misses its start";
  }
  return "";
}

// --- faces ---

void Checker::report_face(Index f, Walk& cycle) {
  cycle.halfedges.clear();
  end_walk(cycle, WalkEnd::Broken, kNoIndex);
  const Index fh = mesh_.face_halfedge(f);
  if (!check_reference(kF, f, "halfedge", kH, fh)) return;
  if (const Index g = record(fh).face; g != f) {
    reporter_.add(kF, f, Invariant::FaceHalfedge, [&] {
      return "halfedge(" + element_name(kF, f) + ") = " + element_name(kH, fh) +
             (g == kNoIndex ? " is a boundary halfedge"
                            : " but face(" + element_name(kH, fh) + ") = " + name(kF, g));
    });
    return;
  }
  walk_cycle(fh, f, cycle);
  check_face_cycle(f, cycle);
}

void Checker::check_face_cycle(Index f, const Walk& cycle) {
  const Index start = cycle.halfedges.front();
  if (cycle.end == WalkEnd::Left) {
    const Index at = cycle.at, before = cycle.halfedges.back();
    const Index g = record(at).face;
    reporter_.add(kH, at, Invariant::FaceCycle, [&] {
      return element_name(kH, at) + " follows " + element_name(kH, before) + " on the cycle of " +
             element_name(kF, f) +
             (g == kNoIndex ? " but is a boundary halfedge"
                            : " but face(" + element_name(kH, at) + ") = " + name(kF, g));
    });
    return;
  }
  if (!cycle.is_closed()) {
    reporter_.add(kH, start, Invariant::NextCycle, [&] {
      return "following next from " + element_name(kH, start) + " (the halfedge of " +
             element_name(kF, f) + ") does not return to it: " + why_open(cycle, false);
    });
    return;
  }
  const std::size_t degree = cycle.halfedges.size();
  if (degree < 3) {
    reporter_.add(kF, f, Invariant::FaceDegree, [&] {
      return element_name(kF, f) + " has a cycle of only " + std::to_string(degree) + " halfedge" +
             (degree == 1 ? "" : "s") + " (a face needs at least 3)";
    });
  }
  // Pairwise for small faces (a triangle costs 3 comparisons); the cycle is short in
  // practice, and a long one is bounded by the halfedges that name this face.
  for (std::size_t i = 1; i < degree; ++i) {
    const Index vi = record(cycle.halfedges[i]).vertex;
    for (std::size_t j = 0; j < i; ++j) {
      if (record(cycle.halfedges[j]).vertex != vi || vi >= n_vertices_) continue;
      reporter_.add(kF, f, Invariant::FaceSimple, [&] {
        return element_name(kF, f) + " visits " + element_name(kV, vi) + " twice (at " +
               element_name(kH, cycle.halfedges[j]) + " and " +
               element_name(kH, cycle.halfedges[i]) + ")";
      });
      return;
    }
  }
}

// --- vertices ---

void Checker::report_vertex(Index v, bool has_outgoing, Walk& fan) {
  fan.halfedges.clear();
  end_walk(fan, WalkEnd::Broken, kNoIndex);
  const glm::dvec3& p = mesh_.vertex_position(v);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    reporter_.add(kV, v, Invariant::FinitePosition, [&] {
      return "position(" + element_name(kV, v) + ") = (" + format_number(p.x) + ", " +
             format_number(p.y) + ", " + format_number(p.z) + ") is not finite";
    });
  }
  const Index vh = mesh_.vertex_halfedge(v);
  if (vh == kNoIndex) {
    if (has_outgoing) {
      reporter_.add(kV, v, Invariant::VertexHalfedge, [&] {
        return element_name(kV, v) + " has no halfedge, but halfedges start at it";
      });
    } else if (!options_.allow_isolated_vertices) {
      reporter_.add(kV, v, Invariant::IsolatedVertex,
                    [&] { return element_name(kV, v) + " has no halfedges (an isolated vertex)"; });
    }
    return;
  }
  if (!check_reference(kV, v, "halfedge", kH, vh)) return;
  if (const Index origin = record(vh).vertex; origin != v) {
    reporter_.add(kV, v, Invariant::VertexHalfedge, [&] {
      return "halfedge(" + element_name(kV, v) + ") = " + element_name(kH, vh) + " but " +
             element_name(kH, vh) + " starts at " + name(kV, origin);
    });
    return;
  }
  walk_fan(v, vh, fan);
  if (!fan.is_closed()) {
    reporter_.add(kV, v, Invariant::VertexFan, [&] {
      return "the fan twin().next() around " + element_name(kV, v) + " from " +
             element_name(kH, vh) + " does not return to it: " + why_open(fan, true);
    });
  }
  check_boundary(v, fan);
  if (fan.is_closed()) check_duplicates(v, fan);
}

void Checker::check_boundary(Index v, const Walk& fan) {
  Index first = kNoIndex, second = kNoIndex;
  std::size_t gaps = 0;
  for (Index h : fan.halfedges) {
    if (record(h).face != kNoIndex) continue;
    if (gaps == 0) first = h;
    if (gaps == 1) second = h;
    ++gaps;
  }
  if (gaps > 1) {
    reporter_.add(kV, v, Invariant::BoundaryGap, [&] {
      return element_name(kV, v) + " has " + std::to_string(gaps) +
             " boundary gaps in its fan (outgoing boundary halfedges " + element_name(kH, first) +
             ", " + element_name(kH, second) + "): surface sheets meet at one vertex";
    });
  }
  const Index vh = mesh_.vertex_halfedge(v);
  if (gaps > 0 && record(vh).face != kNoIndex) {
    reporter_.add(kV, v, Invariant::BoundaryHalfedge, [&] {
      return element_name(kV, v) + " is on the boundary but its halfedge " + element_name(kH, vh) +
             " lies in " + name(kF, record(vh).face) + "; it should be the boundary halfedge " +
             element_name(kH, first);
    });
  }
}

// Two outgoing halfedges of v with the same tip are two edges joining the same vertices.
void Checker::check_duplicates(Index v, const Walk& fan) {
  tips_.clear();
  for (Index h : fan.halfedges) tips_.emplace_back(record(h ^ 1).vertex, h);
  std::sort(tips_.begin(), tips_.end());
  for (std::size_t i = 1; i < tips_.size(); ++i) {
    const auto [tip, h] = tips_[i];
    if (tip != tips_[i - 1].first || tip == v || (!is_local_ && tip < v)) continue;
    const Index other = tips_[i - 1].second;
    if (is_local_) {  // both endpoints may be checked: report each edge once
      if (std::find(duplicates_.begin(), duplicates_.end(), h / 2) != duplicates_.end()) continue;
      duplicates_.push_back(h / 2);
    }
    reporter_.add(kE, h / 2, Invariant::DuplicateEdge, [&] {
      return element_name(kE, h / 2) + " joins " + element_name(kV, v) + " and " + name(kV, tip) +
             ", like " + element_name(kE, other / 2);
    });
  }
}

}  // namespace dgp::detail
