#include "openmesh_side.h"

namespace dgp::bench {

std::size_t build_openmesh(const PolygonSoup& soup, std::size_t reserve_edges, OmMesh& mesh) {
  if (reserve_edges > 0) mesh.reserve(soup.positions.size(), reserve_edges, soup.n_faces());
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(soup.positions.size());
  for (const glm::dvec3& p : soup.positions)
    handles.push_back(mesh.add_vertex(OmMesh::Point(p.x, p.y, p.z)));
  std::size_t refused = 0;
  std::vector<OmMesh::VertexHandle> corners;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    OmMesh::FaceHandle added;
    if (face.size() == 3) {
      added = mesh.add_face(handles[face[0]], handles[face[1]], handles[face[2]]);
    } else {
      corners.clear();
      for (Index i : face) corners.push_back(handles[i]);
      added = mesh.add_face(corners);
    }
    refused += !added.is_valid();
  }
  return refused;
}

std::size_t traverse(const OmMesh& mesh) {
  std::size_t sum = 0;
  for (auto v = mesh.vertices_begin(); v != mesh.vertices_end(); ++v)
    for (auto h = mesh.cvoh_iter(*v); h.is_valid(); ++h)
      sum += std::size_t(mesh.to_vertex_handle(*h).idx());
  for (auto f = mesh.faces_begin(); f != mesh.faces_end(); ++f)
    for (auto v = mesh.cfv_iter(*f); v.is_valid(); ++v) sum += std::size_t(v->idx());
  return sum;
}

void request_status(OmMesh& mesh) {
  mesh.request_vertex_status();
  mesh.request_halfedge_status();
  mesh.request_edge_status();
  mesh.request_face_status();
}

void delete_vertices(OmMesh& mesh, const std::vector<Index>& vertices) {
  for (Index v : vertices) mesh.delete_vertex(OmMesh::VertexHandle(int(v)), true);
}

std::size_t formula_bytes(const OmMesh& mesh) {
  constexpr std::size_t handle = sizeof(OpenMesh::BaseHandle);
  constexpr std::size_t status = sizeof(OpenMesh::Attributes::StatusInfo);
  const std::size_t nv = mesh.n_vertices(), nh = mesh.n_halfedges(), ne = mesh.n_edges(),
                    nf = mesh.n_faces();
  std::size_t bytes = nv * (handle + sizeof(OmMesh::Point)) + nh * 4 * handle + nf * handle;
  // The traits' per-element data (empty structs by default) is a property of 1 byte each.
  bytes += nv * sizeof(OmMesh::VertexData) + nh * sizeof(OmMesh::HalfedgeData) +
           ne * sizeof(OmMesh::EdgeData) + nf * sizeof(OmMesh::FaceData);
  if (mesh.has_vertex_status()) bytes += nv * status;
  if (mesh.has_halfedge_status()) bytes += nh * status;
  if (mesh.has_edge_status()) bytes += ne * status;
  if (mesh.has_face_status()) bytes += nf * status;
  return bytes;
}

}  // namespace dgp::bench
