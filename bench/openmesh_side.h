#pragma once
// OpenMesh's side of the foundation benchmarks, on the same data: a triangle mesh with
// double-precision points, built and traversed the standard way.

#include <cstddef>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "mesh/handles.h"
#include "mesh/soup.h"

namespace dgp::bench {

struct OmTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<OmTraits>;

// add_vertex for every position, then add_face for every face (faces of degree > 3 go
// through the vector overload, which OpenMesh triangulates). A non-zero `reserve_edges`
// reserves the kernel arrays first (vertices and faces from the soup, that many edges).
// Returns the number of faces OpenMesh refused [O(corners)].
std::size_t build_openmesh(const PolygonSoup& soup, std::size_t reserve_edges, OmMesh& mesh);

// The same traversal as ours: voh_iter per vertex (summing to-vertex indices), fv_iter per
// face (summing vertex indices) [O(H)].
std::size_t traverse(const OmMesh& mesh);

// Requests vertex, halfedge, edge and face status (needed to delete) [O(V + E + F)].
void request_status(OmMesh& mesh);

// delete_vertex(v, true) for each listed vertex; requires request_status [O(total degree)].
void delete_vertices(OmMesh& mesh, const std::vector<Index>& vertices);

// Bytes of the kernel arrays from element counts: 4 + sizeof(Point) per vertex, 16 per
// halfedge (face, vertex, next, prev handles), 4 per face, the traits' per-element data
// (1 byte each by default), plus 4 per element of each kind when status is requested [O(1)].
std::size_t formula_bytes(const OmMesh& mesh);

}  // namespace dgp::bench
