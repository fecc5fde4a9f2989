#pragma once
// Data of the local-operation benchmarks: jittered grids of about 10k, 100k and 1M faces
// (triangles, and quads for triangulate), and the edges each batch runs on, picked by
// vertex pair so that OpenMesh, built from the same soup, gets exactly the same edges.

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace dgp::bench {

// A grid of n x n quads with interior vertices jittered as jittered_grid_soup, each quad
// kept as one face ((n+1)^2 vertices, n^2 faces) [O(n^2)].
PolygonSoup jittered_quad_grid_soup(int n, std::uint64_t seed);

// An edge by its two vertices: the halfedge of our edge runs from a to b (a = e.v0()).
struct VertexPair {
  Index a, b;
};

// Up to `count` seeded random interior edges whose closed one-rings (endpoints and their
// neighbours) are pairwise disjoint, so operating on one never changes another's
// neighbourhood and every batch can be resolved before it runs. `region` > 0 draws them
// from the first `region` vertices reached breadth-first from a seeded random vertex
// (the same working set on every mesh size); 0 draws from the whole mesh. `patch` takes
// instead the first such edges in breadth-first order from the vertex nearest the centre
// of the bounding box: one compact patch of the mesh, whatever its size [O(V + E)].
std::vector<VertexPair> pick_edges(const Mesh& mesh, std::size_t count, std::size_t region,
                                   std::uint64_t seed, bool patch = false);

// Our edge indices for the pairs. \throw InvalidInput when a pair is not an edge [O(degree)].
std::vector<Index> resolve_edges(const Mesh& mesh, const std::vector<VertexPair>& pairs);

// Up to `count` distinct seeded random faces, from the faces around `region` vertices
// reached breadth-first as pick_edges (0: the whole mesh); `patch`: the first `count` faces
// around the vertices in breadth-first order from the centre, as pick_edges [O(V + F)].
std::vector<Index> pick_faces(const Mesh& mesh, std::size_t count, std::size_t region,
                              std::uint64_t seed, bool patch = false);

}  // namespace dgp::bench
