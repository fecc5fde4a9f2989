#pragma once
// A bounding volume hierarchy over triangles: nearest-point queries with pruning, and ray
// queries (first hit, any hit, parity count). Built in O(n log n) by splitting at the
// middle of the centroid bounds along the longest axis (at the median when that split is
// lopsided); leaves hold at most 4 triangles. Answers do not depend on the tree's shape:
// ties go to the smaller triangle index.
//
// Example:
//   TriangleBvh bvh = TriangleBvh::from_mesh(mesh);
//   NearestHit q = bvh.closest_point(p);          // q.point, q.distance, q.face
//   if (auto hit = bvh.first_hit({origin, dir})) ...

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"
#include "query/closest_point.h"
#include "query/ray.h"

namespace dgp::query {

struct Triangle {
  glm::dvec3 a{0.0}, b{0.0}, c{0.0};
  Index face = kNoIndex;  // the mesh face it came from (kNoIndex for a bare soup)
};

// Every face of `mesh` fanned from its halfedge's origin into triangles, in face order,
// each tagged with its face [O(F + H)].
std::vector<Triangle> mesh_triangles(const Mesh& mesh);

struct NearestHit {
  glm::dvec3 point{0.0};
  double distance = 0;          // |p - point|
  Index triangle = kNoIndex;    // index in the triangle list the BVH was built from
  Index face = kNoIndex;        // that triangle's face
  glm::dvec3 barycentric{0.0};  // in that triangle
  TriangleRegion region = TriangleRegion::Face;
};

struct RayHit {
  double t = 0;
  glm::dvec3 point{0.0};
  Index triangle = kNoIndex;
  Index face = kNoIndex;
  double u = 0, v = 0;  // barycentric weights of b and c
};

// How many triangles a ray crosses; `is_reliable` is false when a crossing is within a hair
// of an edge, grazes a triangle's plane, or the ray starts on the surface.
struct CrossingCount {
  std::size_t crossings = 0;
  bool is_reliable = true;
  bool starts_on_surface = false;
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  // \throw InvalidInput if a coordinate is not finite, or more than 2^31 triangles
  // [O(n log n) time, O(n) memory].
  explicit TriangleBvh(std::vector<Triangle> triangles);
  static TriangleBvh from_mesh(const Mesh& mesh);  // mesh_triangles(mesh), then the above

  std::size_t size() const { return triangles_.size(); }
  bool empty() const { return triangles_.empty(); }
  std::size_t node_count() const { return nodes_.size(); }
  // Triangle i of the list the BVH was built from [O(1)].
  const Triangle& triangle(Index i) const { return triangles_[position_[i]]; }

  // The point of the triangles closest to p; on a tie, the triangle of smaller index.
  // \throw InvalidInput for an empty BVH or a non-finite p [O(log n) typical].
  NearestHit closest_point(const glm::dvec3& p) const;
  // The hit of smallest t in [t_min, t_max] (ties: smaller triangle index), or nullopt.
  // \throw InvalidInput for a bad ray (checked_ray) [O(log n) typical].
  std::optional<RayHit> first_hit(const Ray& ray) const;
  // Whether the ray hits anything in [t_min, t_max]; stops at the first hit found.
  bool any_hit(const Ray& ray) const;
  // Counts every crossing with t >= t_min (for inside/outside parity).
  CrossingCount count_crossings(const Ray& ray) const;

  // Calls on(k, l) for every pair of triangles k != l (positions in leaf order, each
  // unordered pair once) whose leaves' boxes overlap: a superset of the pairs whose own
  // boxes overlap, for self-intersection (defined in bvh_pairs.h) [O(n log n) typical].
  // Positions in leaf order keep a caller's per-triangle data, stored in that order,
  // contiguous within a leaf.
  template <class OnPair>
  void for_each_leaf_pair(OnPair&& on) const;
  // The same across two BVHs: k in this one, l in `other`.
  template <class OnPair>
  void for_each_leaf_pair(const TriangleBvh& other, OnPair&& on) const;
  // The input index of the triangle at position k in leaf order, and that triangle [O(1)].
  Index input_index(std::size_t k) const { return original_[k]; }
  const Triangle& leaf_triangle(std::size_t k) const { return triangles_[k]; }

 private:
  // Both walks above: `same` when `other` is this tree, so that a node meets itself.
  template <class OnPair>
  void walk_leaf_pairs(const TriangleBvh& other, bool same, OnPair&& on) const;
  struct Node {
    glm::dvec3 lo{0.0}, hi{0.0};
    std::uint32_t index = 0;  // inner: right child (left is the next node); leaf: first
    std::uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
  };
  struct Builder;

  NearestHit nearest_hit(const glm::dvec3& p, std::uint32_t slot) const;
  template <class OnTriangle>
  void walk_ray(const Ray& ray, double& t_max, OnTriangle&& on) const;

  std::vector<Node> nodes_;               // depth first; nodes_[0] is the root
  std::vector<Triangle> triangles_;       // in leaf order
  std::vector<std::uint8_t> degenerate_;  // per triangle in leaf order
  std::vector<Index> original_;           // leaf order -> input index
  std::vector<Index> position_;           // input index -> leaf order
};

}  // namespace dgp::query
