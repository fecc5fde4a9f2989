// Reference extra-credit operations: dissolve_edge (§6.2) and extrude_face (§6.3).
#include <vector>

#include "helpers.h"

namespace dgp::reference {
namespace {

// Whether the faces of h and t share a corner besides h's two ends [O(n log n)].
bool faces_share_another_corner(Halfedge h) {
  const Vertex a = h.vertex(), b = h.tip();
  const std::vector<Index>& corners = detail::sorted_corners(h);
  for (Halfedge g : LoopRange(h.twin())) {
    const Vertex v = g.vertex();
    if (v != a && v != b && detail::contains(corners, v.index())) return true;
  }
  return false;
}

}  // namespace

std::optional<Face> dissolve_edge(Mesh& mesh, Edge e) {
  detail::require_live(mesh, e, "dissolve_edge");
  if (e.is_boundary()) return std::nullopt;
  const Halfedge h = e.halfedge(), t = h.twin();
  const Face f = h.face(), g = t.face();
  if (f == g || faces_share_another_corner(h)) return std::nullopt;

  for (Halfedge o : LoopRange(t))
    if (o != t) o.set_face(f);
  const Halfedge hn = h.next(), hp = h.prev(), tn = t.next(), tp = t.prev();
  hp.set_next(tn);
  tp.set_next(hn);
  if (f.halfedge() == h) f.set_halfedge(hn);
  // Interior edges only, so a boundary endpoint's boundary halfedge is not h or t.
  if (const Vertex a = h.vertex(); a.halfedge() == h) a.set_halfedge(tn);
  if (const Vertex b = t.vertex(); b.halfedge() == t) b.set_halfedge(hn);
  mesh.erase(g);
  mesh.erase(e);
  return f;
}

std::optional<Face> extrude_face(Mesh& mesh, Face f) {
  detail::require_live(mesh, f, "extrude_face");
  std::vector<Halfedge> ring;  // ring[i]: v_i -> v_{i+1}, each to bound quad i
  for (Halfedge g : f.halfedges()) ring.push_back(g);
  const std::size_t n = ring.size();
  std::vector<Vertex> top(n);
  for (std::size_t i = 0; i < n; ++i) top[i] = mesh.new_vertex(ring[i].vertex().position());
  std::vector<Halfedge> cap(n), up(n);  // cap[i]: u_i -> u_{i+1} in f; up[i]: v_i -> u_i
  for (std::size_t i = 0; i < n; ++i) cap[i] = mesh.new_edge(top[i], top[(i + 1) % n]);
  for (std::size_t i = 0; i < n; ++i) up[i] = mesh.new_edge(ring[i].vertex(), top[i]);
  for (std::size_t i = 0; i < n; ++i) {
    // Quad i: v_i -> v_{i+1} -> u_{i+1} -> u_i.
    const Halfedge cycle[4] = {ring[i], up[(i + 1) % n], cap[i].twin(), up[i].twin()};
    const Face quad = mesh.new_face();
    for (int k = 0; k < 4; ++k) {
      cycle[k].set_next(cycle[(k + 1) % 4]);
      cycle[k].set_face(quad);
    }
    quad.set_halfedge(ring[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    cap[i].set_next(cap[(i + 1) % n]);
    cap[i].set_face(f);
    top[i].set_halfedge(cap[i]);
  }
  f.set_halfedge(cap[0]);
  return f;
}

}  // namespace dgp::reference
