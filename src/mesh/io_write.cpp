// What the writers are handed: a soup, or a mesh read in place. Both are checked whole
// before a file is opened, so a refused write leaves no partial file behind.

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/errors.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

bool is_finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

[[noreturn]] void throw_broken(Index f, const char* what) {
  throw TopologyError("write_mesh: " + element_name(ElementKind::Face, f) + " " + what +
                      " (the mesh is broken; run validate())");
}

std::string too_few_corners(const char* caller, std::size_t f, std::size_t degree) {
  return std::string(caller) + ": face " + std::to_string(f) + " has " + std::to_string(degree) +
         " corners (at least 3 needed)";
}

}  // namespace

WriteSource::WriteSource(const PolygonSoup& soup)
    : soup_(&soup), n_vertices_(soup.positions.size()), n_faces_(soup.n_faces()) {
  const auto& fb = soup.face_begin;
  if (fb.empty() || fb.front() != 0 || fb.back() != soup.corners.size() ||
      !std::is_sorted(fb.begin(), fb.end())) {
    throw InvalidInput("write_soup: face_begin is not a valid offset table");
  }
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!is_finite(soup.positions[v])) {
      throw InvalidInput("write_soup: vertex " + std::to_string(v) +
                         " has a non-finite coordinate");
    }
  }
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    if (face.size() < 3) throw InvalidInput(too_few_corners("write_soup", f, face.size()));
    max_degree_ = std::max(max_degree_, face.size());
    for (Index i : face) {
      if (i >= soup.positions.size()) {
        throw InvalidInput("write_soup: face " + std::to_string(f) + " names vertex " +
                           std::to_string(i) + " (the soup has " +
                           std::to_string(soup.positions.size()) + ")");
      }
    }
  }
}

// One pass over the faces: every cycle closes over live vertices (a TopologyError first,
// as to_soup gives), then the positions, then the degrees. Elements are named by their
// index in the mesh.
WriteSource::WriteSource(const Mesh& mesh)
    : mesh_(&mesh), n_vertices_(mesh.n_vertices()), n_faces_(mesh.n_faces()) {
  const auto n_vertex_slots = static_cast<Index>(mesh.vertex_slots());
  if (n_vertices_ != n_vertex_slots) {
    vertex_map_.assign(n_vertex_slots, kNoIndex);
    Index next = 0;
    for (Index v = 0; v < n_vertex_slots; ++v)
      if (!mesh.is_erased(ElementKind::Vertex, v)) vertex_map_[v] = next++;
  }
  const std::size_t n_halfedges = mesh.halfedge_slots();
  Index small_face = kNoIndex;
  std::size_t small_degree = 0;
  const auto n_face_slots = static_cast<Index>(mesh.face_slots());
  for (Index f = 0; f < n_face_slots; ++f) {
    if (mesh.is_erased(ElementKind::Face, f)) continue;
    const Index start = mesh.face_halfedge(f);
    Index h = start;
    std::size_t degree = 0;
    do {
      if (h >= n_halfedges || degree >= n_halfedges)
        throw_broken(f, "has a cycle that does not close");
      const HalfedgeRecord& record = mesh.halfedge_record(h);
      if (record.vertex >= n_vertex_slots || mesh.is_erased(ElementKind::Vertex, record.vertex))
        throw_broken(f, "has a corner without a live vertex");
      ++degree;
      h = record.next;
    } while (h != start);
    if (degree < 3 && small_face == kNoIndex) {
      small_face = f;
      small_degree = degree;
    }
    max_degree_ = std::max(max_degree_, degree);
  }
  for (Index v = 0; v < n_vertex_slots; ++v) {
    if (!mesh.is_erased(ElementKind::Vertex, v) && !is_finite(mesh.vertex_position(v))) {
      throw InvalidInput("write_mesh: vertex " + std::to_string(v) +
                         " has a non-finite coordinate");
    }
  }
  if (small_face != kNoIndex)
    throw InvalidInput(too_few_corners("write_mesh", small_face, small_degree));
}

}  // namespace dgp::detail
