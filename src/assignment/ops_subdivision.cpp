// Subdivision's framework operations, Ops::insert_vertex and Ops::quadrangulate (handout
// A2 §5): the connectivity of linear and Catmull-Clark subdivision, which is not a local
// operation of A1, so the framework provides it to the student and the reference alike.
#include <string>
#include <vector>

#include "assignment/ops.h"

namespace dgp {
namespace {

template <class H>
void require_live(const Mesh& mesh, H x, const char* call) {
  if (x.is_null())
    throw InvalidHandle(std::string(call) + ": called with a null " + kind_name(H::kind));
  if (x.mesh() != &mesh)
    throw InvalidHandle(std::string(call) + ": " + to_string(x) + " belongs to another mesh");
  mesh.check(x, H::kind, call);
}

// h = a->b keeps its origin and becomes a->m; the new edge m->b follows it on h's side and
// b->m precedes t (now m->a) on t's side.
Vertex insert_midpoint(Mesh& mesh, Edge e) {
  const Halfedge h = e.halfedge(), t = h.twin();
  const Vertex a = h.vertex(), b = t.vertex();
  const Halfedge hn = h.next(), tp = t.prev();
  const Face t_face = t.face();
  const Vertex m = mesh.new_vertex(0.5 * (a.position() + b.position()));
  const Halfedge mb = mesh.new_edge(m, b), bm = mb.twin();
  t.set_vertex(m);
  h.set_next(mb);
  mb.set_next(hn);
  mb.set_face(h.face());
  tp.set_next(bm);
  bm.set_next(t);
  bm.set_face(t_face);
  if (!t_face.is_null() && t_face.halfedge() == t) t_face.set_halfedge(bm);  // keeps origin b
  if (b.halfedge() == t) b.set_halfedge(bm);  // the boundary halfedge if t was one
  m.set_halfedge(t.is_boundary() ? t : mb);   // m's outgoing boundary halfedge if any
  return m;
}

// Corners h_0 .. h_{2n-1} from f.halfedge(): h_{2i} runs from old corner c_i to inserted
// m_i. Quad i is (h_{2i-1}, h_{2i}, m_i->z, z->m_{i-1}); quad 0 keeps f.
Vertex quadrangulate_face(Mesh& mesh, Face f, std::vector<Halfedge>& corners) {
  corners.clear();
  for (Halfedge h : f.halfedges()) corners.push_back(h);
  const std::size_t n = corners.size() / 2;
  glm::dvec3 centroid(0.0);
  for (std::size_t i = 0; i < n; ++i) centroid += corners[2 * i].vertex().position();
  const Vertex z = mesh.new_vertex(centroid / double(n));
  Halfedge previous_out;  // z -> m_{i-1}
  Halfedge first_in;      // m_0 -> z
  for (std::size_t i = 0; i < n; ++i) {
    const Halfedge in = mesh.new_edge(corners[2 * i].tip(), z), out = in.twin();
    const Face quad = i == 0 ? f : mesh.new_face();
    const Halfedge before = corners[(2 * i + 2 * n - 1) % (2 * n)], from_corner = corners[2 * i];
    from_corner.set_next(in);
    for (Halfedge g : {before, from_corner, in}) g.set_face(quad);
    if (i > 0) {
      in.set_next(previous_out);
      previous_out.set_next(before);
      previous_out.set_face(quad);
    } else {
      first_in = in;
    }
    quad.set_halfedge(from_corner);
    previous_out = out;
  }
  // Quad 0's last side z -> m_{n-1} is the last edge's out.
  first_in.set_next(previous_out);
  previous_out.set_next(corners[2 * n - 1]);
  previous_out.set_face(f);
  z.set_halfedge(previous_out);
  return z;
}

}  // namespace

Vertex Ops::insert_vertex(Edge e, std::string_view why) {
  require_live(mesh_, e, "Ops::insert_vertex");
  const std::string target = element_name(ElementKind::Edge, e.index());
  before_operation("insert_vertex", target);
  const Vertex m = insert_midpoint(mesh_, e);
  if (recorder_ || options_.journal)
    after_operation("insert_vertex(" + target + ")", step_label("insert", target, why),
                    {{ElementKind::Edge, e.index()}, {ElementKind::Vertex, m.index()}});
  return m;
}

Vertex Ops::quadrangulate(Face f, std::string_view why) {
  require_live(mesh_, f, "Ops::quadrangulate");
  const int degree = f.degree();
  const std::string target = element_name(ElementKind::Face, f.index());
  if (degree % 2 != 0 || degree < 6)
    throw InvalidInput("Ops::quadrangulate: " + target + " has " + std::to_string(degree) +
                       " corners; it takes a face of even degree 2n >= 6 whose every edge was "
                       "split by insert_vertex");
  before_operation("quadrangulate", target);
  thread_local std::vector<Halfedge> corners;  // reused: no allocation per face
  const Vertex z = quadrangulate_face(mesh_, f, corners);
  if (recorder_ || options_.journal)
    after_operation("quadrangulate(" + target + ")", step_label("quadrangulate", target, why),
                    {{ElementKind::Face, f.index()}, {ElementKind::Vertex, z.index()}});
  return z;
}

}  // namespace dgp
