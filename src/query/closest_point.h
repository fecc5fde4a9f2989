#pragma once
// Closest points on a segment and on a triangle, with the region of the triangle the point
// falls in (its inside, one of its edges, one of its corners). Exact region classification
// for proper triangles (Ericson, Real-Time Collision Detection, 5.1.5); a degenerate
// triangle (zero area: collinear or repeated corners) is handled as its longest segment.
//
// Example:
//   TrianglePoint q = closest_point_on_triangle(p, a, b, c);
//   if (q.region == TriangleRegion::Face) ...  // p projects inside the triangle

#include <glm/vec3.hpp>

namespace dgp::query {

// Which feature of triangle (a, b, c) holds the closest point. Edges are named by their
// corners: EdgeAB is the segment a-b (exclusive of its corners).
enum class TriangleRegion { Face, EdgeAB, EdgeBC, EdgeCA, VertexA, VertexB, VertexC };

// "face", "edge ab", ..., "vertex c".
const char* to_string(TriangleRegion region);

struct SegmentPoint {
  glm::dvec3 point{0.0};
  double t = 0;                 // point = a + t (b - a), t in [0, 1]; 0 when a == b
  double distance_squared = 0;  // |p - point|^2
};

struct TrianglePoint {
  glm::dvec3 point{0.0};
  glm::dvec3 barycentric{1, 0, 0};  // weights of a, b, c: point = u a + v b + w c, sum 1, >= 0
  TriangleRegion region = TriangleRegion::VertexA;
  double distance_squared = 0;  // |p - point|^2
};

// The point of segment a-b closest to p (a == b is allowed: the point a).
// \throw InvalidInput if a coordinate is not finite [O(1)].
SegmentPoint closest_point_on_segment(const glm::dvec3& p, const glm::dvec3& a,
                                      const glm::dvec3& b);

// The point of triangle (a, b, c) closest to p, its barycentric coordinates and region; a
// point exactly on an edge or corner is classified as that edge or corner. Degenerate
// triangles give the closest point of their three sides. \throw InvalidInput if a
// coordinate is not finite [O(1)].
TrianglePoint closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                        const glm::dvec3& b, const glm::dvec3& c);

// The same without the finiteness check, for inner loops (the BVH) that checked once.
TrianglePoint closest_point_on_triangle_unchecked(const glm::dvec3& p, const glm::dvec3& a,
                                                  const glm::dvec3& b, const glm::dvec3& c);

// The same for a triangle known to be proper (!is_degenerate_triangle(a, b, c)): the BVH
// decides that once per triangle at build time instead of once per query.
TrianglePoint closest_point_on_proper_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                               const glm::dvec3& b, const glm::dvec3& c);

// Only |p - closest point|^2, the cheapest form (no region, no barycentric) [O(1)].
double distance_squared_to_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                    const glm::dvec3& c);

// True when the triangle has (relatively) zero area: |ab x ac| <= 1e-14 |longest side|^2.
bool is_degenerate_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace dgp::query
