// Reference edge collapse (handout A1 §4). The checks come first and write nothing; the
// surgery follows OpenMesh's collapse: b survives, a's halfedges move to b, and each
// vanishing triangle keeps its edge at b and drops its edge at a.
#include <algorithm>

#include "helpers.h"

namespace dgp::reference {
namespace {

// The side of e seen from s (h or t): its face, if any, and whether it is a triangle.
struct Side {
  Halfedge s;
  bool is_triangle = false;
  Vertex apex;  // the triangle's third corner; null for a polygon or the boundary
};

Side side_of(Halfedge s) {
  Side side;
  side.s = s;
  side.is_triangle = detail::is_triangle_side(s);
  if (side.is_triangle) side.apex = s.next().tip();
  return side;
}

// (1): a triangle side whose other two edges are both on the boundary.
bool is_lone_triangle(const Side& side) {
  return side.is_triangle && side.s.next().twin().is_boundary() &&
         side.s.prev().twin().is_boundary();
}

// (6): the faces across a triangle side's other two edges are one face.
bool glues_face_to_itself(const Side& side) {
  if (!side.is_triangle) return false;
  const Face x = side.s.next().twin().face(), y = side.s.prev().twin().face();
  return x == y && !x.is_null();
}

// (3): every common neighbour of a and b is the apex of a triangle side [O(deg log deg)].
bool link_condition_holds(Vertex a, Vertex b, Vertex vl, Vertex vr) {
  const std::vector<Index>& around_a = detail::sorted_neighbors(a);
  for (Vertex w : b.neighbors())
    if (w != vl && w != vr && detail::contains(around_a, w.index())) return false;
  return true;
}

// (5): the collapse would leave a pillow, a closed part of just two faces (then glued
// along all their edges). Each vanishing triangle takes one face with it, so that is a
// closed part of 2 + (triangle sides) faces now: any edge of a tetrahedron or of a quad
// pillow, or v0v1 of a quad pillow with one quad cut in two. The search stops past that
// many faces [O(the degrees of at most 5 faces)].
bool leaves_pillow(const Side& hs, const Side& ts) {
  if (hs.s.is_boundary() || ts.s.is_boundary()) return false;
  const std::size_t limit = 2 + std::size_t(hs.is_triangle) + std::size_t(ts.is_triangle);
  std::vector<Face> part = {hs.s.face()};
  for (std::size_t k = 0; k < part.size(); ++k) {
    for (Halfedge g : part[k].halfedges()) {
      if (g.twin().is_boundary()) return false;
      const Face across = g.twin().face();
      if (std::find(part.begin(), part.end(), across) != part.end()) continue;
      if (part.size() == limit) return false;
      part.push_back(across);
    }
  }
  return true;
}

// (7): a face around a that is not next to e holds b. A triangle holding a and b would
// hold the edge ab, so only polygons are searched.
bool face_holds_both(Halfedge h) {
  const Vertex a = h.vertex(), b = h.tip();
  const Face f = h.face(), g = h.twin().face();
  for (Halfedge o : a.outgoing()) {
    const Face p = o.face();
    if (p.is_null() || p == f || p == g || detail::is_triangle_side(o)) continue;
    if (detail::face_has_corner(o, b)) return true;
  }
  return false;
}

bool is_collapse_refused(Halfedge h, const Side& hs, const Side& ts) {
  const Vertex a = h.vertex(), b = h.tip();
  const bool pinches = a.is_boundary() && b.is_boundary() && !h.edge().is_boundary();
  if (is_lone_triangle(hs) || is_lone_triangle(ts)) return true;          // (1)
  if (!hs.apex.is_null() && hs.apex == ts.apex) return true;              // (2)
  if (!link_condition_holds(a, b, hs.apex, ts.apex)) return true;         // (3)
  if (pinches) return true;                                               // (4)
  if (leaves_pillow(hs, ts)) return true;                                 // (5)
  if (glues_face_to_itself(hs) || glues_face_to_itself(ts)) return true;  // (6)
  return face_holds_both(h);                                              // (7)
}

// Takes side s out of the merged vertex's neighbourhood. A triangle vanishes: its edge
// at b is kept (s.next() on h's side, s.prev() on t's side) and glued to its edge at a,
// which is returned for erasure. Otherwise s just leaves its loop; returns a null edge.
Edge close_side(const Side& side, bool is_h_side) {
  const Halfedge s = side.s;
  if (side.is_triangle) {
    const Halfedge keep = is_h_side ? s.next() : s.prev(), drop = is_h_side ? s.prev() : s.next();
    detail::glue_triangle_edges(keep, drop);
    return drop.edge();
  }
  const Halfedge next = s.next();
  s.prev().set_next(next);
  if (const Face f = s.face(); !f.is_null() && f.halfedge() == s) f.set_halfedge(next);
  return {};
}

}  // namespace

std::optional<Vertex> collapse_edge(Mesh& mesh, Edge e) {
  detail::require_live(mesh, e, "collapse_edge");
  const Halfedge h = e.halfedge(), t = h.twin();
  const Side hs = side_of(h), ts = side_of(t);
  if (is_collapse_refused(h, hs, ts)) return std::nullopt;

  const Vertex a = h.vertex(), b = t.vertex();
  const Halfedge hn = h.next();  // b -> ..., survives on every path
  const Face f = h.face(), g = t.face();
  b.set_position(0.5 * (a.position() + b.position()));
  for (Halfedge o : a.outgoing()) o.set_vertex(b);  // links are untouched so far
  // Each side reads its links afresh: the first may have relinked a halfedge the second
  // sees (around a vertex of degree 2 in a polygon mesh).
  const Edge dropped_h = close_side(hs, true);
  const Edge dropped_t = close_side(ts, false);
  if (b.halfedge() == t) b.set_halfedge(hn);
  detail::adjust_outgoing(b);

  mesh.erase(e);
  mesh.erase(a);
  if (!dropped_h.is_null()) mesh.erase(dropped_h), mesh.erase(f);
  if (!dropped_t.is_null()) mesh.erase(dropped_t), mesh.erase(g);
  return b;
}

}  // namespace dgp::reference
