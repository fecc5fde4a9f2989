// Assignment A6: closest-point and ray queries. Read handouts/A6-closest-point.md first;
// the contracts are in src/assignment/queries.h. Replace each `throw` with your code (and
// drop [[maybe_unused]] once you use the parameter).
#include "assignment/track.h"

namespace dgp::student {

// The point of triangle (a, b, c) closest to p, and its distance.
ClosestPoint closest_point_on_triangle([[maybe_unused]] const glm::dvec3& p,
                                       [[maybe_unused]] const glm::dvec3& a,
                                       [[maybe_unused]] const glm::dvec3& b,
                                       [[maybe_unused]] const glm::dvec3& c) {
  throw NotImplemented("closest_point_on_triangle", "A6 §2");
}

// The point of the mesh closest to p, trying every face.
ClosestPoint closest_point_on_mesh([[maybe_unused]] const Mesh& mesh,
                                   [[maybe_unused]] const glm::dvec3& p) {
  throw NotImplemented("closest_point_on_mesh", "A6 §3");
}

// A BVH over the mesh's faces: median split along the longest axis, leaves of at most 8.
Bvh build_bvh([[maybe_unused]] const Mesh& mesh) { throw NotImplemented("build_bvh", "A6 §4"); }

// closest_point_on_mesh's answer, found through the BVH by skipping boxes that are too far.
ClosestPoint closest_point_bvh([[maybe_unused]] const Mesh& mesh, [[maybe_unused]] const Bvh& bvh,
                               [[maybe_unused]] const glm::dvec3& p) {
  throw NotImplemented("closest_point_bvh", "A6 §5");
}

// Möller–Trumbore: where origin + t * direction (t >= 0) meets triangle (a, b, c).
std::optional<TriangleHit> ray_triangle_intersect([[maybe_unused]] const glm::dvec3& origin,
                                                  [[maybe_unused]] const glm::dvec3& direction,
                                                  [[maybe_unused]] const glm::dvec3& a,
                                                  [[maybe_unused]] const glm::dvec3& b,
                                                  [[maybe_unused]] const glm::dvec3& c) {
  throw NotImplemented("ray_triangle_intersect", "A6 §6");
}

// Extra credit: whether closed triangles (p0, p1, p2) and (q0, q1, q2) share a point.
bool triangles_intersect([[maybe_unused]] const glm::dvec3& p0,
                         [[maybe_unused]] const glm::dvec3& p1,
                         [[maybe_unused]] const glm::dvec3& p2,
                         [[maybe_unused]] const glm::dvec3& q0,
                         [[maybe_unused]] const glm::dvec3& q1,
                         [[maybe_unused]] const glm::dvec3& q2) {
  throw NotImplemented("triangles_intersect", "A6 §7.1");
}

// Extra credit: the pairs of faces that intersect away from what they share, trying every pair.
std::vector<FacePair> self_intersections_naive([[maybe_unused]] const Mesh& mesh) {
  throw NotImplemented("self_intersections_naive", "A6 §7.2");
}

// Extra credit: self_intersections_naive's pairs, comparing only faces in overlapping boxes.
std::vector<FacePair> self_intersections_bvh([[maybe_unused]] const Mesh& mesh,
                                             [[maybe_unused]] const Bvh& bvh) {
  throw NotImplemented("self_intersections_bvh", "A6 §7.3");
}

}  // namespace dgp::student
