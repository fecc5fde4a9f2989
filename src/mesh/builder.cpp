// build_mesh: analyses the soup (builder_checks.cpp), then, only when nothing is wrong,
// fills the mesh's arrays at their final size and hands them to the mesh (no new_edge per
// edge). Edge e's halfedge 2e is its first corner in soup order and 2e+1 the opposite
// corner or a boundary halfedge, so the mesh is the same for the same soup, and face f's
// halfedge runs from its first soup corner to its second.
#include "mesh/builder.h"

#include <malloc.h>
#include <numeric>
#include <utility>

#include "mesh/big_array.h"
#include "mesh/builder_impl.h"

namespace dgp {
namespace {

using build::is_corner;
using build::Topology;

// Soup vertex -> mesh vertex; isolated vertices get kNoIndex when dropped. Returns the
// number dropped. When all are kept the map is the identity and is left empty until the
// mesh is done (one array fewer at the peak).
std::size_t map_vertices(const Topology& t, IsolatedVertices mode, std::vector<Index>& map) {
  if (mode == IsolatedVertices::Keep) return 0;
  detail::assign_huge(map, t.n_vertices, kNoIndex);
  Index kept = 0;
  for (Index v = 0; v < t.n_vertices; ++v)
    if (mode == IsolatedVertices::Keep || t.vertex_used[v]) map[v] = kept++;
  return t.n_vertices - kept;
}

// A corner opens a new edge unless its mate came first.
Index count_edges(const detail::UnsetArray<Index>& mate) {
  Index n_edges = 0;
  for (Index c = 0; c < mate.size(); ++c) n_edges += !is_corner(mate[c]) || mate[c] > c;
  return n_edges;
}

// Turns mate into each corner's halfedge, in place, and appends the records (reserved, not
// filled first, so their pages are touched only as they are written): a corner that opens
// an edge gets 2e for the next edge e, its mate 2e+1 (mate[m] is already done). An
// unpaired corner's 2e+1 is a boundary halfedge. An owned soup's corners are given back as
// they are read.
void number_halfedges(detail::UnsetArray<Index>& mate, const std::vector<Index>& corners,
                      bool is_owned, const std::vector<Index>& map,
                      std::vector<HalfedgeRecord>& records) {
  detail::ConsumedFront<Index> read(corners);
  for (Index c = 0; c < mate.size(); ++c) {
    const Index m = mate[c], v = map.empty() ? corners[c] : map[corners[c]];
    if (!is_corner(m) || m > c) {
      mate[c] = Index(records.size());
      records.push_back({kNoIndex, kNoIndex, v, kNoIndex});
      records.push_back({});
    } else {
      mate[c] = mate[m] ^ 1u;
      records[mate[c]].vertex = v;
    }
    if (is_owned) read.passed(c);
  }
}

// Each face's cycle, in soup order, and each boundary halfedge's origin (its twin's tip).
// An empty face_begin stands for n_faces triangles. The halfedge array is given back as it
// is read.
std::vector<Index> link_faces(const std::vector<std::size_t>& face_begin, std::size_t n_faces,
                              const detail::UnsetArray<Index>& halfedge,
                              std::vector<HalfedgeRecord>& records) {
  std::vector<Index> face_halfedge;
  detail::reserve_huge(face_halfedge, n_faces);
  detail::ConsumedFront read(halfedge);
  const bool is_triangles = face_begin.empty();
  for (Index f = 0; f < n_faces; ++f) {
    const Index begin = is_triangles ? 3 * f : Index(face_begin[f]);
    const Index end = is_triangles ? begin + 3 : Index(face_begin[f + 1]);
    for (Index c = begin; c < end; ++c) {
      const Index h = halfedge[c], n = halfedge[c + 1 == end ? begin : c + 1];
      records[h].face = f;
      records[h].next = n;
      records[n].prev = h;
    }
    face_halfedge.push_back(halfedge[begin]);
    read.passed(begin);
  }
  for (Index h = 1; h < records.size(); h += 2)
    if (records[h].face == kNoIndex) records[h].vertex = records[records[h ^ 1u].next].vertex;
  return face_halfedge;
}

// Gives every vertex its outgoing halfedge (the last corner's in soup order, found by
// walking the faces, or the boundary one on the boundary) and links every boundary
// halfedge x->y to the boundary halfedge leaving y (unique, as no vertex is complex).
std::vector<Index> link_boundary(const std::vector<Index>& face_halfedge, std::size_t n_vertices,
                                 std::vector<HalfedgeRecord>& records) {
  std::vector<Index> out;
  detail::assign_huge(out, n_vertices, kNoIndex);
  for (const Index start : face_halfedge) {
    Index h = start;
    do {
      out[records[h].vertex] = h;
      h = records[h].next;
    } while (h != start);
  }
  const auto is_boundary = [&](Index h) { return (h & 1u) && records[h].face == kNoIndex; };
  for (Index b = 1; b < records.size(); b += 2)
    if (is_boundary(b)) out[records[b].vertex] = b;
  for (Index b = 1; b < records.size(); b += 2) {
    if (!is_boundary(b)) continue;
    const Index n = out[records[b ^ 1u].vertex];  // b ends where its twin starts
    records[b].next = n;
    records[n].prev = b;
  }
  return out;
}

// The kept vertices' positions: the soup's own array when it may be taken and all are kept.
std::vector<glm::dvec3> kept_positions(PolygonSoup* owned, const PolygonSoup& soup,
                                       const std::vector<Index>& map, std::size_t n_kept) {
  if (map.empty() && owned != nullptr) return std::move(owned->positions);
  if (map.empty()) return soup.positions;
  std::vector<glm::dvec3> positions;
  positions.reserve(n_kept);
  for (Index v = 0; v < map.size(); ++v)
    if (map[v] != kNoIndex) positions.push_back(soup.positions[v]);
  return positions;
}

// The mesh of a soup that passed every check, written straight into arrays of the final
// size. Each array is released as soon as the next step does not need it (the analysis'
// scratch first; an owned triangle soup's face offsets are gone already), and the corners
// of an owned soup and the per-corner halfedges page by page as they are read, while the
// records are appended (touched as written), so the peak is the records and positions plus
// one index per corner. `owned` is the soup when the caller gave it up: its positions move
// into the mesh and it is left empty.
BuildResult emit(Topology& t, const BuildOptions& options, PolygonSoup* owned) {
  BuildResult result;
  result.dropped_isolated = map_vertices(t, options.isolated, result.vertex_map);
  const std::size_t n_kept = t.n_vertices - result.dropped_isolated;
  detail::UnsetArray<Index> halfedge = std::move(t.mate);
  const PolygonSoup& soup = *t.soup;
  const std::size_t n_faces = t.n_faces;
  t = Topology{};
  // The scratch's arrays below 1 MB came from the heap, which keeps freed blocks resident
  // (up to malloc's trim threshold) unless asked to give them back.
  ::malloc_trim(0);
  const std::size_t n_halfedges = 2 * std::size_t(count_edges(halfedge));
  std::vector<HalfedgeRecord> records;
  detail::reserve_huge(records, n_halfedges);
  number_halfedges(halfedge, soup.corners, owned != nullptr, result.vertex_map, records);
  if (owned != nullptr) detail::free_array(owned->corners);
  std::vector<Index> face_halfedge = link_faces(soup.face_begin, n_faces, halfedge, records);
  detail::free_array(halfedge);
  if (owned != nullptr) detail::free_array(owned->face_begin);
  std::vector<Index> vertex_halfedge = link_boundary(face_halfedge, n_kept, records);
  result.mesh.adopt_storage(std::move(records), std::move(vertex_halfedge),
                            kept_positions(owned, soup, result.vertex_map, n_kept),
                            std::move(face_halfedge));
  if (owned != nullptr) *owned = PolygonSoup{};
  if (options.isolated == IsolatedVertices::Keep) {
    detail::reserve_huge(result.vertex_map, n_kept);
    result.vertex_map.resize(n_kept);
    std::iota(result.vertex_map.begin(), result.vertex_map.end(), Index(0));
  }
  return result;
}

BuildResult analyse_and_emit(const PolygonSoup& soup, const BuildOptions& options,
                             PolygonSoup* owned) {
  const detail::MappedLargeBlocks mapped;
  Topology t = build::analyse(soup, options, "build_mesh", owned);
  if (!t.problems.empty()) {
    if (owned != nullptr) build::restore_face_offsets(t, *owned);
    throw BuildError(build::format_problems(t, options.max_problems), t.problems.size());
  }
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
