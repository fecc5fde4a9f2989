// Helpers shared by the reference local operations.
#include "helpers.h"

#include <algorithm>

namespace dgp::reference::detail {
namespace {
// Two buffers, so that a caller may hold one vertex's neighbours and one face's corners.
std::vector<Index>& neighbor_buffer() {
  thread_local std::vector<Index> buffer;
  return buffer;
}
std::vector<Index>& corner_buffer() {
  thread_local std::vector<Index> buffer;
  return buffer;
}
}  // namespace

Halfedge find_halfedge(Vertex a, Vertex b) {
  for (Halfedge h : a.outgoing())
    if (h.tip() == b) return h;
  return {};
}

bool are_neighbors(Vertex a, Vertex b) {
  const Halfedge start_a = a.halfedge(), start_b = b.halfedge();
  Halfedge ha = start_a, hb = start_b;
  // A fan that does not close by then is broken: find_halfedge throws for it.
  for (std::size_t steps = 0; steps < a.mesh()->halfedge_slots(); ++steps) {
    if (ha.tip() == b || hb.tip() == a) return true;
    ha = ha.twin().next();
    hb = hb.twin().next();
    if (ha == start_a || hb == start_b) return false;  // one whole fan without the other
  }
  return !find_halfedge(a, b).is_null();
}

// next(next(h)) == prev(h) reads one record fewer than next(next(next(h))) == h.
bool is_triangle_side(Halfedge h) { return !h.is_boundary() && h.next().next() == h.prev(); }

bool face_has_corner(Halfedge h, Vertex v) {
  for (Halfedge g : LoopRange(h))
    if (g.vertex() == v) return true;
  return false;
}

void replace_in_loop(Halfedge old, Halfedge by) {
  const Halfedge next = old.next(), prev = old.prev();
  by.set_next(next);
  prev.set_next(by);
  const Face face = old.face();
  by.set_face(face);
  if (!face.is_null() && face.halfedge() == old) face.set_halfedge(by);
}

void glue_triangle_edges(Halfedge keep, Halfedge drop) {
  const Halfedge outer = drop.twin();
  replace_in_loop(outer, keep);
  // outer's origin loses outer and gains keep in the same place of its fan; drop's
  // origin loses drop, whose neighbour in the fan is keep's twin.
  if (const Vertex v = outer.vertex(); v.halfedge() == outer) v.set_halfedge(keep);
  if (const Vertex v = drop.vertex(); v.halfedge() == drop) v.set_halfedge(keep.twin());
}

void adjust_outgoing(Vertex v) {
  for (Halfedge h : v.outgoing()) {
    if (!h.is_boundary()) continue;
    if (v.halfedge() != h) v.set_halfedge(h);
    return;
  }
}

const std::vector<Index>& sorted_neighbors(Vertex v) {
  std::vector<Index>& out = neighbor_buffer();
  out.clear();
  for (Vertex w : v.neighbors()) out.push_back(w.index());
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<Index>& sorted_corners(Halfedge h) {
  std::vector<Index>& out = corner_buffer();
  out.clear();
  for (Halfedge g : LoopRange(h)) out.push_back(g.vertex().index());
  std::sort(out.begin(), out.end());
  return out;
}

bool contains(const std::vector<Index>& sorted, Index i) {
  return std::binary_search(sorted.begin(), sorted.end(), i);
}

}  // namespace dgp::reference::detail
