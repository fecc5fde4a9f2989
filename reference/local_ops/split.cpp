// Reference edge split (handout A1 §3).
#include "helpers.h"

namespace dgp::reference {
namespace {

// Cuts the quad (o, o1, o2, o3) by a new edge from o's origin to o1's tip. The quad's face
// keeps the front triangle (o, o1, new) when keep_front, else the back one (new, o2, o3);
// the other triangle gets a new face. Layout as OpenMesh's TriConnectivity::split.
void cut_quad(Mesh& mesh, Halfedge o, bool keep_front) {
  const Halfedge o1 = o.next(), o2 = o1.next(), o3 = o2.next();
  const Face old = o.face(), added = mesh.new_face();
  const Halfedge back = mesh.new_edge(o.vertex(), o1.tip()), front = back.twin();
  o1.set_next(front);
  front.set_next(o);
  o3.set_next(back);
  back.set_next(o2);
  const Face f_front = keep_front ? old : added, f_back = keep_front ? added : old;
  for (Halfedge g : {o, o1, front}) g.set_face(f_front);
  for (Halfedge g : {back, o2, o3}) g.set_face(f_back);
  f_front.set_halfedge(o);
  f_back.set_halfedge(o3);
}

}  // namespace

std::optional<Vertex> split_edge(Mesh& mesh, Edge e) {
  detail::require_live(mesh, e, "split_edge");
  const Halfedge h = e.halfedge(), t = h.twin();
  const Vertex a = h.vertex(), b = t.vertex();
  const bool cut_h = detail::is_triangle_side(h), cut_t = detail::is_triangle_side(t);
  // (1): a pillow's edge; both cuts would join m to the same third corner.
  if (cut_h && cut_t && h.next().tip() == t.next().tip()) return std::nullopt;
  const Halfedge hp = h.prev(), tn = t.next();

  const Vertex m = mesh.new_vertex(0.5 * (a.position() + b.position()));
  const Halfedge am = mesh.new_edge(a, m), ma = am.twin();
  // h keeps its tip b and now starts at m; the new edge a-m goes in front of it on h's
  // side and after t on t's side.
  h.set_vertex(m);
  hp.set_next(am);
  am.set_next(h);
  am.set_face(h.face());
  t.set_next(ma);
  ma.set_next(tn);
  ma.set_face(t.face());
  if (a.halfedge() == h) a.set_halfedge(am);  // am lies where h was, in the same face
  m.set_halfedge(t.is_boundary() ? ma : h);   // the boundary halfedge when there is one

  if (cut_h) cut_quad(mesh, h, true);    // (m, b, c) keeps h's face
  if (cut_t) cut_quad(mesh, ma, false);  // (b, m, d) keeps t's face
  return m;
}

}  // namespace dgp::reference
