#pragma once
// The bridge between dgp::Mesh and OpenMesh (double-precision points). OpenMesh is a
// cross-check dependency only: nothing outside src/crosscheck includes this header.

#include <cstddef>
#include <vector>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace dgp::crosscheck {

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
};
using OmTriMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;
using OmPolyMesh = OpenMesh::PolyMesh_ArrayKernelT<OpenMeshTraits>;

// An OpenMesh copy of a dgp::Mesh and the vertex correspondence between the two.
template <class OMesh>
struct OpenMeshCopy {
  OMesh mesh;
  std::vector<OpenMesh::VertexHandle> handle_of;  // ours vertex index -> handle (invalid if erased)
  std::vector<Index> index_of;                    // OpenMesh vertex idx -> ours index
};

// Copies `mesh` into OpenMesh: live vertices in index order (add_vertex), then live faces
// in index order, each from its halfedge (add_face). Status flags are requested, so the
// copy supports deletion. \throw InvalidInput if OMesh is OmTriMesh and a face is not a
// triangle; TopologyError if OpenMesh refuses a face [O(V + H)].
template <class OMesh>
OpenMeshCopy<OMesh> to_openmesh(const Mesh& mesh);

// The soup of an OpenMesh mesh: non-deleted vertices in handle order (packed), then
// non-deleted faces in handle order, each from its halfedge [O(V + H)].
template <class OMesh>
PolygonSoup soup_from_openmesh(const OMesh& mesh);

// OpenMesh counts skipping deleted elements, and its boundary loops, found by walking
// next_halfedge from every unvisited boundary halfedge [O(V + H)].
struct OpenMeshCounts {
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
};
template <class OMesh>
OpenMeshCounts openmesh_counts(const OMesh& mesh);

extern template OpenMeshCopy<OmTriMesh> to_openmesh<OmTriMesh>(const Mesh&);
extern template OpenMeshCopy<OmPolyMesh> to_openmesh<OmPolyMesh>(const Mesh&);
extern template PolygonSoup soup_from_openmesh<OmTriMesh>(const OmTriMesh&);
extern template PolygonSoup soup_from_openmesh<OmPolyMesh>(const OmPolyMesh&);
extern template OpenMeshCounts openmesh_counts<OmTriMesh>(const OmTriMesh&);
extern template OpenMeshCounts openmesh_counts<OmPolyMesh>(const OmPolyMesh&);

}  // namespace dgp::crosscheck
