// Reference edge flip (handout A1 §2).
#include "helpers.h"

namespace dgp::reference {
namespace {

// The refusal rules of the contract, numbered as there; h is interior.
bool is_flip_refused(Halfedge h) {
  const Halfedge t = h.twin();
  const Vertex c = h.next().tip(), d = t.next().tip();
  if (c == d) return true;                       // (2)
  if (detail::are_neighbors(c, d)) return true;  // (3)
  // (4): h's face trades corner b for d, t's face trades a for c.
  return detail::face_has_corner(h, d) || detail::face_has_corner(t, c);
}

}  // namespace

std::optional<Edge> flip_edge(Mesh& mesh, Edge e) {
  detail::require_live(mesh, e, "flip_edge");
  if (e.is_boundary()) return std::nullopt;  // (1)
  const Halfedge h = e.halfedge(), t = h.twin();
  if (is_flip_refused(h)) return std::nullopt;

  const Halfedge hn = h.next(), hp = h.prev(), tn = t.next(), tp = t.prev();
  const Halfedge hnn = hn.next(), tnn = tn.next();
  const Vertex a = h.vertex(), b = t.vertex();
  const Face f = h.face(), g = t.face();
  // h now runs d -> c in f, which trades hn for tn; t runs c -> d in g, which trades tn
  // for hn. Same moves as OpenMesh's TriConnectivity::flip on triangles.
  h.set_vertex(tn.tip());
  t.set_vertex(hn.tip());
  h.set_next(hnn);
  hp.set_next(tn);
  tn.set_next(h);
  tn.set_face(f);
  t.set_next(tnn);
  tp.set_next(hn);
  hn.set_next(t);
  hn.set_face(g);
  if (f.halfedge() == hn) f.set_halfedge(h);
  if (g.halfedge() == tn) g.set_halfedge(t);
  // a and b each lost one edge; an interior vertex may have stored it (a boundary one
  // stores its boundary halfedge, which is untouched).
  if (a.halfedge() == h) a.set_halfedge(tn);
  if (b.halfedge() == t) b.set_halfedge(hn);
  return e;
}

}  // namespace dgp::reference
