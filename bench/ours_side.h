#pragma once
// Our side of the foundation benchmarks: the traversal, the deletions before a garbage
// collection, and the memory formula.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace dgp::bench {

// One full circulator traversal: for every vertex its outgoing halfedges (summing tip
// indices), for every face its vertices (summing indices). Returns the sum [O(H)].
std::size_t traverse(const Mesh& mesh);

// Seeded random interior vertices, pairwise at least 3 edges apart, whose incident faces add
// up to about `face_fraction` of the mesh's faces. Deleting them leaves a manifold mesh
// with one hole per vertex [O(V + F)].
std::vector<Index> pick_deletions(const Mesh& mesh, double face_fraction, std::uint64_t seed);

// Erases each listed vertex with its incident faces and edges, turning its link into a
// boundary loop. Requires the vertices picked by pick_deletions [O(total degree)].
void delete_vertices(Mesh& mesh, const std::vector<Index>& vertices);

// Bytes of the four arrays, from slot counts: 16 per halfedge record, 4 + 24 per vertex
// (halfedge index, dvec3 position), 4 per face (halfedge index) [O(1)].
std::size_t formula_bytes(const Mesh& mesh);

}  // namespace dgp::bench
