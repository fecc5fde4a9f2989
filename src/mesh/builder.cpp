// build_mesh: analyses the soup (builder_checks.cpp), then, only when nothing is wrong,
// fills the mesh's arrays at their final size and hands them to the mesh (no new_edge per
// edge). Edge e's halfedge 2e is its first corner in soup order and 2e+1 the opposite
// corner or a boundary halfedge, so the mesh is the same for the same soup, and face f's
// halfedge runs from its first soup corner to its second.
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

// Turns mate into each corner's halfedge, in place: a corner that opens an edge (its mate
// comes later, or it has none) gets 2e for the next edge e, its mate 2e+1. An unpaired
// corner's 2e+1 is a boundary halfedge. Returns the number of edges.
Index number_halfedges(std::vector<Index>& mate) {
  Index n_edges = 0;
  for (Index c = 0; c < mate.size(); ++c) {
    const Index m = mate[c];
    mate[c] = !is_corner(m) || m > c ? 2 * n_edges++ : mate[m] ^ 1u;  // mate[m] is done
  }
  return n_edges;
}

// The halfedge records at their final size: each face's cycle in soup order, then the
// boundary halfedges (those without a face), each from its twin's tip.
std::vector<HalfedgeRecord> emit_records(const PolygonSoup& soup, const std::vector<Index>& halfedge,
                                         const std::vector<Index>& map, Index n_edges,
                                         std::vector<Index>& face_halfedge) {
  std::vector<HalfedgeRecord> records(2 * std::size_t(n_edges));
  face_halfedge.resize(soup.n_faces());
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const Index begin = Index(soup.face_begin[f]), end = Index(soup.face_begin[f + 1]);
    for (Index c = begin; c < end; ++c) {
      const Index h = halfedge[c], n = halfedge[c + 1 == end ? begin : c + 1];
      records[h].vertex = map[soup.corners[c]];
      records[h].face = Index(f);
      records[h].next = n;
      records[n].prev = h;
    }
    face_halfedge[f] = halfedge[begin];
  }
  for (Index h = 1; h < records.size(); h += 2)
    if (records[h].face == kNoIndex) records[h].vertex = records[records[h ^ 1u].next].vertex;
  return records;
}

// Gives every vertex its outgoing halfedge (the last corner's in soup order, the boundary
// one on the boundary) and links every boundary halfedge x->y to the boundary halfedge
// leaving y (unique, as no vertex is complex).
std::vector<Index> link_boundary(const std::vector<Index>& halfedge, std::size_t n_vertices,
                                 std::vector<HalfedgeRecord>& records) {
  std::vector<Index> out(n_vertices, kNoIndex);
  for (const Index h : halfedge) out[records[h].vertex] = h;
  for (const Index h : halfedge)
    if (records[h ^ 1u].face == kNoIndex) out[records[h ^ 1u].vertex] = h ^ 1u;
  for (const Index h : halfedge) {
    const Index b = h ^ 1u;
    if (records[b].face != kNoIndex) continue;
    const Index n = out[records[h].vertex];  // b ends where h starts
    records[b].next = n;
    records[n].prev = b;
  }
  return out;
}

// The kept vertices' positions: the soup's own array when it may be taken and all are kept.
std::vector<glm::dvec3> kept_positions(PolygonSoup* owned, const PolygonSoup& soup,
                                       const std::vector<Index>& map, std::size_t n_kept) {
  if (owned != nullptr && n_kept == soup.positions.size()) return std::move(owned->positions);
  std::vector<glm::dvec3> positions;
  positions.reserve(n_kept);
  for (Index v = 0; v < map.size(); ++v)
    if (map[v] != kNoIndex) positions.push_back(soup.positions[v]);
  return positions;
}

// The mesh of a soup that passed every check, written straight into arrays of the final
// size. The analysis' scratch is released first, so the peak is the soup, one index per
// corner and the mesh. `owned` is the soup when the caller gave it up (its positions move).
BuildResult emit(Topology& t, const BuildOptions& options, PolygonSoup* owned) {
  BuildResult result;
  result.dropped_isolated = map_vertices(t, options.isolated, result.vertex_map);
  const std::size_t n_kept = t.n_vertices - result.dropped_isolated;
  std::vector<Index> halfedge = std::move(t.mate);
  const PolygonSoup& soup = *t.soup;
  t = Topology{};  // the analysis' scratch is not needed any more
  const Index n_edges = number_halfedges(halfedge);
  std::vector<Index> face_halfedge;
  std::vector<HalfedgeRecord> records =
      emit_records(soup, halfedge, result.vertex_map, n_edges, face_halfedge);
  std::vector<Index> vertex_halfedge = link_boundary(halfedge, n_kept, records);
  halfedge = {};
  result.mesh.adopt_storage(std::move(records), std::move(vertex_halfedge),
                            kept_positions(owned, soup, result.vertex_map, n_kept),
                            std::move(face_halfedge));
  return result;
}

BuildResult analyse_and_emit(const PolygonSoup& soup, const BuildOptions& options,
                             PolygonSoup* owned) {
  Topology t = build::analyse(soup, options, "build_mesh");
  if (!t.problems.empty())
    throw BuildError(build::format_problems(t, options.max_problems), t.problems.size());
  return emit(t, options, owned);
}

}  // namespace

std::vector<BuildProblem> check_soup(const PolygonSoup& soup, const BuildOptions& options) {
  const Topology t = build::analyse(soup, options, "check_soup");
  return build::format_problems(t, options.max_problems);
}

BuildResult build_mesh(const PolygonSoup& soup, const BuildOptions& options) {
  return analyse_and_emit(soup, options, nullptr);
}

BuildResult build_mesh(PolygonSoup&& soup, const BuildOptions& options) {
  return analyse_and_emit(soup, options, &soup);
}

Mesh mesh_from_soup(const PolygonSoup& soup, const BuildOptions& options) {
  return build_mesh(soup, options).mesh;
}

}  // namespace dgp
