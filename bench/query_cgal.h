#pragma once
// CGAL's AABB tree over the same triangles as ours, behind a CGAL-free interface so only
// query_cgal.cpp pays CGAL's compile time.

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "query/bvh.h"

namespace dgp::bench {

class CgalTree {
 public:
  // Copies the triangles into CGAL's Triangle_3 (not timed); builds nothing yet.
  explicit CgalTree(const std::vector<query::Triangle>& triangles);
  ~CgalTree();
  CgalTree(const CgalTree&) = delete;
  CgalTree& operator=(const CgalTree&) = delete;

  // AABB_tree::rebuild over the triangles: the hierarchy only.
  void build();
  // AABB_tree::accelerate_distance_queries(): the kd-tree of hint points that CGAL's
  // nearest-point queries use (built lazily on the first query otherwise).
  void accelerate();
  // |p - tree.closest_point(p)| [O(log n) typical].
  double closest_distance(const glm::dvec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgp::bench
