// dgp::Mesh <-> OpenMesh. Vertices and faces go across in our index order, so a mesh
// without garbage keeps its vertex numbering on both sides.
#include "crosscheck/bridge.h"

#include <string>
#include <type_traits>

#include "mesh/errors.h"

namespace dgp::crosscheck {
namespace {

OpenMesh::Vec3d to_om(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

template <class OMesh>
void request_status(OMesh& mesh) {
  mesh.request_vertex_status();
  mesh.request_halfedge_status();
  mesh.request_edge_status();
  mesh.request_face_status();
}

}  // namespace

template <class OMesh>
OpenMeshCopy<OMesh> to_openmesh(const Mesh& mesh) {
  OpenMeshCopy<OMesh> copy;
  request_status(copy.mesh);
  copy.handle_of.assign(mesh.vertex_slots(), OpenMesh::VertexHandle());
  for (Vertex v : mesh.vertices()) {
    copy.handle_of[v.index()] = copy.mesh.add_vertex(to_om(v.position()));
    copy.index_of.push_back(v.index());
  }
  std::vector<OpenMesh::VertexHandle> corners;
  for (Face f : mesh.faces()) {
    corners.clear();
    for (Vertex v : f.vertices()) corners.push_back(copy.handle_of[v.index()]);
    if (std::is_same_v<OMesh, OmTriMesh> && corners.size() != 3)
      throw InvalidInput("to_openmesh: " + to_string(f) + " is not a triangle (degree " +
                         std::to_string(corners.size()) + ")");
    if (!copy.mesh.add_face(corners).is_valid())
      throw TopologyError("to_openmesh: OpenMesh refused " + to_string(f));
  }
  return copy;
}

template <class OMesh>
PolygonSoup soup_from_openmesh(const OMesh& mesh) {
  PolygonSoup soup;
  std::vector<Index> packed(mesh.n_vertices(), kNoIndex);
  for (auto v : mesh.vertices()) {  // skips deleted vertices
    packed[v.idx()] = static_cast<Index>(soup.positions.size());
    const OpenMesh::Vec3d& p = mesh.point(v);
    soup.positions.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<Index> corners;
  for (auto f : mesh.faces()) {
    corners.clear();
    for (auto v : mesh.fv_range(f)) corners.push_back(packed[v.idx()]);
    soup.add_face(corners);
  }
  return soup;
}

template <class OMesh>
OpenMeshCounts openmesh_counts(const OMesh& mesh) {
  OpenMeshCounts counts;
  for ([[maybe_unused]] auto v : mesh.vertices()) ++counts.vertices;
  for ([[maybe_unused]] auto e : mesh.edges()) ++counts.edges;
  for ([[maybe_unused]] auto f : mesh.faces()) ++counts.faces;
  std::vector<bool> visited(mesh.n_halfedges(), false);
  for (auto h : mesh.halfedges()) {
    if (visited[h.idx()] || !mesh.is_boundary(h)) continue;
    ++counts.boundary_loops;
    // A valid loop returns to h; the step cap guards against a broken one.
    auto g = h;
    for (std::size_t steps = 0; !visited[g.idx()] && steps < mesh.n_halfedges(); ++steps) {
      visited[g.idx()] = true;
      g = mesh.next_halfedge_handle(g);
    }
  }
  return counts;
}

template OpenMeshCopy<OmTriMesh> to_openmesh<OmTriMesh>(const Mesh&);
template OpenMeshCopy<OmPolyMesh> to_openmesh<OmPolyMesh>(const Mesh&);
template PolygonSoup soup_from_openmesh<OmTriMesh>(const OmTriMesh&);
template PolygonSoup soup_from_openmesh<OmPolyMesh>(const OmPolyMesh&);
template OpenMeshCounts openmesh_counts<OmTriMesh>(const OmTriMesh&);
template OpenMeshCounts openmesh_counts<OmPolyMesh>(const OmPolyMesh&);

}  // namespace dgp::crosscheck
