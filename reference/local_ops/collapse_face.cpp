// Reference face collapse (handout A1 §6.1): every check first, then one surgery that
// merges all corners into the origin of f.halfedge(), like an edge collapse per side.
#include <algorithm>
#include <utility>
#include <vector>

#include "helpers.h"

namespace dgp::reference {
namespace {

struct Ring {
  std::vector<Halfedge> sides;    // sides[i]: v_i -> v_{i+1}, in f
  std::vector<Vertex> corners;    // v_i
  std::vector<Index> sorted;      // corner indices, sorted
  std::vector<bool> is_triangle;  // the face across sides[i] is a triangle
};

Ring ring_of(Face f) {
  Ring ring;
  for (Halfedge g : f.halfedges()) {
    ring.sides.push_back(g);
    ring.corners.push_back(g.vertex());
    ring.sorted.push_back(g.vertex().index());
    ring.is_triangle.push_back(detail::is_triangle_side(g.twin()));
  }
  std::sort(ring.sorted.begin(), ring.sorted.end());
  return ring;
}

bool is_corner(const Ring& ring, Vertex v) { return detail::contains(ring.sorted, v.index()); }

// Every corner interior, and the faces across f's edges pairwise distinct.
bool is_isolated_from_boundary_and_itself(const Ring& ring) {
  std::vector<Index> across;
  for (std::size_t i = 0; i < ring.sides.size(); ++i) {
    if (ring.corners[i].is_boundary()) return false;
    across.push_back(ring.sides[i].twin().face().index());
  }
  std::sort(across.begin(), across.end());
  return std::adjacent_find(across.begin(), across.end()) == across.end();
}

// No chord between corners; each outside vertex next to several corners is the apex of
// the triangle across the edge joining exactly those two; and at least 3 such vertices.
bool outside_neighbors_merge_cleanly(const Ring& ring) {
  const std::size_t n = ring.corners.size();
  std::vector<std::pair<Index, std::size_t>> outside;  // (vertex, corner position)
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex before = ring.corners[(i + n - 1) % n], after = ring.corners[(i + 1) % n];
    for (Vertex w : ring.corners[i].neighbors()) {
      if (!is_corner(ring, w))
        outside.emplace_back(w.index(), i);
      else if (w != before && w != after)
        return false;
    }
  }
  std::sort(outside.begin(), outside.end());
  std::size_t distinct = 0;
  for (std::size_t k = 0; k < outside.size(); ++distinct) {
    std::size_t end = k;
    while (end < outside.size() && outside[end].first == outside[k].first) ++end;
    if (end - k > 2) return false;
    if (end - k == 2) {
      std::size_t i = outside[k].second;  // the edge v_i v_{i+1} must join the two
      const std::size_t j = outside[k + 1].second;
      if (i == 0 && j == n - 1)
        i = n - 1;
      else if (j != i + 1)
        return false;
      const Halfedge across = ring.sides[i].twin();
      if (!ring.is_triangle[i] || across.next().tip().index() != outside[k].first) return false;
    }
    k = end;
  }
  return distinct >= 3;
}

// Every face around a corner, other than f, holds one corner, or two if it is across an
// edge of f.
bool no_face_holds_two_corners(const Ring& ring, Face f) {
  for (Vertex v : ring.corners) {
    for (Halfedge o : v.outgoing()) {
      const Face p = o.face();
      if (p.is_null() || p == f) continue;
      int held = 0;
      for (Vertex w : p.vertices()) held += is_corner(ring, w);
      const bool across_f = o.twin().face() == f || o.prev().twin().face() == f;
      if (held != (across_f ? 2 : 1)) return false;
    }
  }
  return true;
}

// The surgery; the checks above have passed.
Vertex merge_ring(Mesh& mesh, Face f, const Ring& ring) {
  const std::size_t n = ring.corners.size();
  const Vertex m = ring.corners[0];
  // A halfedge out of m that survives: the first triangle's kept edge, or else the
  // neighbour of sides[0] around v_0 (no triangle can drop it then).
  Halfedge keep_out = ring.sides[0].twin().next();
  for (std::size_t i = 0; i < n; ++i)
    if (ring.is_triangle[i]) keep_out = ring.sides[i].twin().next();
  glm::dvec3 centroid(0.0);
  for (Vertex v : ring.corners) centroid += v.position();
  for (std::size_t i = 1; i < n; ++i)
    for (Halfedge o : ring.corners[i].outgoing()) o.set_vertex(m);
  std::vector<Edge> dropped;
  for (std::size_t i = 0; i < n; ++i) {
    const Halfedge o = ring.sides[i].twin();  // v_{i+1} -> v_i, in the neighbour
    if (ring.is_triangle[i]) {
      // The triangle (v_{i+1}, v_i, x): keep its edge v_i x, drop x v_{i+1}.
      const Halfedge keep = o.next(), drop = o.prev();
      detail::glue_triangle_edges(keep, drop);
      dropped.push_back(drop.edge());
      continue;
    }
    const Halfedge next = o.next();
    o.prev().set_next(next);
    if (const Face p = o.face(); p.halfedge() == o) p.set_halfedge(next);
  }
  m.set_position(centroid / double(n));
  if (m.halfedge() != keep_out) m.set_halfedge(keep_out);

  for (std::size_t i = 0; i < n; ++i) {
    if (ring.is_triangle[i]) mesh.erase(ring.sides[i].twin().face());
    mesh.erase(ring.sides[i].edge());
  }
  for (Edge e : dropped) mesh.erase(e);
  for (std::size_t i = 1; i < n; ++i) mesh.erase(ring.corners[i]);
  mesh.erase(f);
  return m;
}

}  // namespace

std::optional<Vertex> collapse_face(Mesh& mesh, Face f) {
  detail::require_live(mesh, f, "collapse_face");
  const Ring ring = ring_of(f);
  if (!is_isolated_from_boundary_and_itself(ring) || !outside_neighbors_merge_cleanly(ring) ||
      !no_face_holds_two_corners(ring, f))
    return std::nullopt;
  return merge_ring(mesh, f, ring);
}

}  // namespace dgp::reference
