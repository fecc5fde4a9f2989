// build_mesh: analyses the soup (builder_checks.cpp), then, only when nothing is wrong,
// emits the mesh through the public Mesh API. Edge e's halfedge 2e is its first corner in
// soup order and 2e+1 the opposite corner or a boundary halfedge, so the mesh is the same
// for the same soup, and face f's halfedge runs from its first soup corner to its second.
#include "mesh/builder.h"

#include <utility>

#include "mesh/builder_impl.h"

namespace dgp {
namespace {

using build::is_corner;
using build::Topology;

// Soup vertex -> mesh vertex; isolated vertices get kNoIndex when dropped. Returns the
// number dropped.
std::size_t map_vertices(const Topology& t, IsolatedVertices mode, std::vector<Index>& map) {
  map.assign(t.n_vertices, kNoIndex);
  Index kept = 0;
  for (Index v = 0; v < t.n_vertices; ++v)
    if (mode == IsolatedVertices::Keep || t.vertex_used[v]) map[v] = kept++;
  return t.n_vertices - kept;
}

// A corner opens a new edge unless its mate came first; an unpaired corner's edge gets a
// boundary halfedge.
bool opens_edge(const Topology& t, Index c) { return !is_corner(t.mate[c]) || t.mate[c] > c; }

// Allocates the edges in corner order and returns each corner's halfedge: 2e for the
// corner that opens edge e, 2e+1 for its mate (or the boundary halfedge).
std::vector<Index> emit_edges(Topology& t, const std::vector<Index>& map, Mesh& mesh) {
  const Index nc = Index(t.succ.size());
  std::vector<Index> halfedge = std::move(t.scratch.corners);
  halfedge.resize(nc);  // every entry is written before it is read
  for (Index c = 0; c < nc; ++c) {
    if (opens_edge(t, c))
      halfedge[c] =
          mesh.new_edge(mesh.vertex(map[t.origin(c)]), mesh.vertex(map[t.target(c)])).index();
    else
      halfedge[c] = halfedge[t.mate[c]] ^ 1u;
  }
  return halfedge;
}

// Faces in soup order, each cycle linked by next and starting at its first corner.
void emit_faces(const Topology& t, const std::vector<Index>& halfedge, Mesh& mesh) {
  const PolygonSoup& soup = *t.soup;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const Face face = mesh.new_face();
    const Index begin = Index(soup.face_begin[f]), end = Index(soup.face_begin[f + 1]);
    for (Index c = begin; c < end; ++c) {
      const Halfedge h = mesh.halfedge(halfedge[c]);
      h.set_face(face);
      h.set_next(mesh.halfedge(halfedge[t.succ[c]]));
    }
    face.set_halfedge(mesh.halfedge(halfedge[begin]));
  }
}

// Links every boundary halfedge x->y to the boundary halfedge leaving y (unique, as no
// vertex is complex) and gives every vertex its outgoing halfedge, the boundary one on
// the boundary.
void link_boundary(Topology& t, const std::vector<Index>& halfedge, const std::vector<Index>& map,
                   Mesh& mesh) {
  const Index nc = Index(halfedge.size());
  std::vector<Index>& out = t.scratch.vertices[3];  // per soup vertex
  out.assign(t.n_vertices, kNoIndex);
  for (Index c = 0; c < nc; ++c) out[t.origin(c)] = halfedge[c];
  // The boundary halfedge opposite an unpaired corner u->v runs v->u.
  for (Index c = 0; c < nc; ++c)
    if (!is_corner(t.mate[c])) out[t.target(c)] = halfedge[c] ^ 1u;
  for (Index c = 0; c < nc; ++c)
    if (!is_corner(t.mate[c]))
      mesh.halfedge(halfedge[c] ^ 1u).set_next(mesh.halfedge(out[t.origin(c)]));
  for (Index v = 0; v < t.n_vertices; ++v)
    if (out[v] != kNoIndex) mesh.vertex(map[v]).set_halfedge(mesh.halfedge(out[v]));
}

// The mesh of a soup that passed every check.
BuildResult emit(Topology& t, const BuildOptions& options) {
  BuildResult result;
  result.dropped_isolated = map_vertices(t, options.isolated, result.vertex_map);
  std::size_t n_edges = 0;
  for (Index c = 0; c < t.succ.size(); ++c) n_edges += opens_edge(t, c);
  Mesh& mesh = result.mesh;
  mesh.reserve(t.n_vertices - result.dropped_isolated, n_edges, t.soup->n_faces());
  for (Index v = 0; v < t.n_vertices; ++v)
    if (result.vertex_map[v] != kNoIndex) mesh.new_vertex(t.soup->positions[v]);
  const std::vector<Index> halfedge = emit_edges(t, result.vertex_map, mesh);
  emit_faces(t, halfedge, mesh);
  link_boundary(t, halfedge, result.vertex_map, mesh);
  return result;
}

}  // namespace

std::vector<BuildProblem> check_soup(const PolygonSoup& soup, const BuildOptions& options) {
  const Topology t = build::analyse(soup, options, "check_soup");
  return build::format_problems(t, options.max_problems);
}

BuildResult build_mesh(const PolygonSoup& soup, const BuildOptions& options) {
  Topology t = build::analyse(soup, options, "build_mesh");
  if (!t.problems.empty())
    throw BuildError(build::format_problems(t, options.max_problems), t.problems.size());
  return emit(t, options);
}

Mesh mesh_from_soup(const PolygonSoup& soup, const BuildOptions& options) {
  return build_mesh(soup, options).mesh;
}

}  // namespace dgp
