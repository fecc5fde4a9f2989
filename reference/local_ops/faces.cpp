// Reference face triangulation (handout A1 §5).
#include "helpers.h"

namespace dgp::reference {
namespace {

// Whether the fan apex v (origin of h0) already has an edge to a corner of the face other
// than its two neighbours in the face [O((n + deg v) log n)].
bool fan_duplicates_an_edge(Halfedge h0) {
  const Vertex v = h0.vertex();
  const Vertex skip1 = h0.tip(), skip2 = h0.prev().vertex();
  const std::vector<Index>& corners = detail::sorted_corners(h0);
  for (Vertex w : v.neighbors())
    if (w != skip1 && w != skip2 && detail::contains(corners, w.index())) return true;
  return false;
}

}  // namespace

std::optional<Face> triangulate_face(Mesh& mesh, Face f) {
  detail::require_live(mesh, f, "triangulate_face");
  const Halfedge h0 = f.halfedge();
  if (detail::is_triangle_side(h0)) return f;
  if (fan_duplicates_an_edge(h0)) return std::nullopt;

  // Cycle h0 (v -> v1), h1, ..., hl (v_{n-1} -> v). Each step closes the triangle
  // (start, hk, new edge back to v); the twin of that edge starts the next triangle.
  const Vertex v = h0.vertex();
  const Halfedge last = h0.prev();
  Halfedge start = h0, hk = h0.next();
  Face face = f;
  while (hk.next() != last) {
    const Halfedge after = hk.next();
    const Halfedge back = mesh.new_edge(hk.tip(), v), out = back.twin();
    hk.set_next(back);
    back.set_next(start);
    back.set_face(face);
    const Face next_face = mesh.new_face();
    out.set_next(after);
    for (Halfedge g : {out, after}) g.set_face(next_face);
    next_face.set_halfedge(out);
    start = out, hk = after, face = next_face;
  }
  last.set_next(start);
  last.set_face(face);
  return f;
}

}  // namespace dgp::reference
