#pragma once
// Distances between two meshes by area-uniform sampling: the symmetric Hausdorff distance,
// both one-sided ones, and the mean and RMS distance, with the sample count and seed stated
// so a figure can be reproduced. Each side's point set is `samples` points drawn uniformly
// by area from its surface plus every one of its vertices; each point's distance to the
// other mesh is exact (BVH closest point).
//
// Example:
//   MeshDistance d = mesh_distance(a, b, {.samples = 100000, .seed = 1});
//   double h = d.relative(d.hausdorff);  // as a fraction of a's bounding-box diagonal

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp::query {

struct SamplingOptions {
  std::size_t samples = 100000;  // area-uniform points per mesh (vertices come on top)
  std::uint64_t seed = 1;        // std::mt19937_64 seed; the sides use seed and seed + 1
};

struct MeshDistance {
  double hausdorff = 0;         // max of the two one-sided distances
  double hausdorff_a_to_b = 0;  // max over a's points of the distance to b
  double hausdorff_b_to_a = 0;
  double mean = 0;          // mean over the points of both sides
  double rms = 0;           // root mean square over the points of both sides
  double diagonal = 0;      // bounding-box diagonal of a
  std::size_t samples = 0;  // area-uniform points per side, as requested
  std::uint64_t seed = 0;

  // d / diagonal, or d itself when the diagonal is zero.
  double relative(double d) const { return diagonal > 0 ? d / diagonal : d; }
};

// `count` points uniformly distributed by area on the faces of `mesh` (fan-triangulated),
// from a std::mt19937_64 seeded with `seed`; the same on every standard library. A mesh
// whose faces all have zero area gives its face corners in turn.
// \throw InvalidInput if the mesh has no faces [O(F + count log F)].
std::vector<glm::dvec3> sample_surface(const Mesh& mesh, std::size_t count, std::uint64_t seed);

// The distances between a and b (see the file comment). Both must have faces.
// \throw InvalidInput otherwise, or for more than 10^8 samples
// [O((F + S + V) log F) for S samples].
MeshDistance mesh_distance(const Mesh& a, const Mesh& b, const SamplingOptions& options = {});

}  // namespace dgp::query
