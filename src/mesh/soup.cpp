// to_soup: the inverse of the builder. It reads the raw records, so a broken mesh gives a
// TopologyError instead of a hang.
#include "mesh/soup.h"

#include <string>

#include "mesh/errors.h"
#include "mesh/mesh.h"

namespace dgp {
namespace {

[[noreturn]] void throw_broken(Index f, const char* what) {
  throw TopologyError("to_soup: " + element_name(ElementKind::Face, f) + " " + what +
                      " (the mesh is broken; run validate())");
}

// Appends face f's corners, starting at its halfedge and following next.
void append_face(const Mesh& mesh, Index f, const std::vector<Index>& vertex_map,
                 PolygonSoup& soup) {
  const std::size_t n_halfedges = mesh.halfedge_slots();
  const Index start = mesh.face_halfedge(f);
  Index h = start;
  for (std::size_t steps = 0;; ++steps) {
    if (h >= n_halfedges || steps >= n_halfedges)
      throw_broken(f, "has a cycle that does not close");
    const HalfedgeRecord& record = mesh.halfedge_record(h);
    if (record.vertex >= vertex_map.size() || vertex_map[record.vertex] == kNoIndex)
      throw_broken(f, "has a corner without a live vertex");
    soup.corners.push_back(vertex_map[record.vertex]);
    h = record.next;
    if (h == start) break;
  }
  soup.face_begin.push_back(soup.corners.size());
}

}  // namespace

PolygonSoup to_soup(const Mesh& mesh) {
  PolygonSoup soup;
  std::vector<Index> vertex_map(mesh.vertex_slots(), kNoIndex);
  soup.positions.reserve(mesh.n_vertices());
  for (Index v = 0; v < mesh.vertex_slots(); ++v) {
    if (mesh.is_erased(ElementKind::Vertex, v)) continue;
    vertex_map[v] = Index(soup.positions.size());
    soup.positions.push_back(mesh.vertex_position(v));
  }
  soup.corners.reserve(mesh.n_halfedges());
  soup.face_begin.reserve(mesh.n_faces() + 1);
  for (Index f = 0; f < mesh.face_slots(); ++f)
    if (!mesh.is_erased(ElementKind::Face, f)) append_face(mesh, f, vertex_map, soup);
  return soup;
}

}  // namespace dgp
