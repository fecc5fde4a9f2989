#pragma once
// Inside or outside a closed triangle mesh. Fast path: the parity of the crossings of three
// rays in fixed directions (through the BVH). When a ray passes within a hair of an edge,
// grazes a face or the three disagree, the generalised winding number decides (the sum of
// the solid angles of all triangles over 4 pi: 1 inside, 0 outside, exact for a closed mesh).
//
// Example:
//   InsideTest inside(mesh);
//   if (inside.contains(p)) ...

#include <glm/vec3.hpp>

#include "mesh/mesh.h"
#include "query/bvh.h"

namespace dgp::query {

// Generalised winding number of the triangles around p: sum of signed solid angles / 4 pi
// (Van Oosterom and Strackee's formula). 1 inside and 0 outside a closed, outward-oriented
// mesh; fractional near an open mesh's hole. \throw InvalidInput for a non-finite p [O(n)].
double winding_number(const std::vector<Triangle>& triangles, const glm::dvec3& p);

class InsideTest {
 public:
  // \throw InvalidInput unless `mesh` is closed (no boundary) and has faces [O(n log n)].
  explicit InsideTest(const Mesh& mesh);

  // Whether p is inside the closed mesh; a point on the surface (within 1e-12 of the
  // bounding-box diagonal) counts as inside.
  // \throw InvalidInput for a non-finite p [O(log n) typical, O(n) on the fallback].
  bool contains(const glm::dvec3& p) const;

  // How many contains() calls needed the winding-number fallback so far (for tests).
  std::size_t fallbacks() const { return fallbacks_; }

 private:
  std::vector<Triangle> triangles_;
  TriangleBvh bvh_;
  double surface_tolerance_ = 0;  // closer than this to a triangle: on the surface
  mutable std::size_t fallbacks_ = 0;
};

}  // namespace dgp::query
