// Closest points on segments and triangles. The triangle follows Ericson's region tests:
// each Voronoi region of a corner or edge is decided from dot products of the sides with
// p - corner, so no square root or normal is needed and every region is tested exactly
// once; the face region is what remains.
#include "query/closest_point.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "mesh/errors.h"

namespace dgp::query {
namespace {

// Barycentric weights this close to 0 or 1 (relative) are snapped onto the edge or corner,
// so that a point on an edge is not called "face" because of one rounding error.
constexpr double kSnap = 1e-12;
// |ab x ac| below this fraction of the longest side squared: a zero-area triangle.
constexpr double kDegenerate = 1e-12;

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double length2(const glm::dvec3& v) { return glm::dot(v, v); }

SegmentPoint segment_point(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = length2(ab);
  double t = len2 > 0 ? glm::dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (t < kSnap) t = 0;
  if (t > 1 - kSnap) t = 1;
  SegmentPoint s;
  s.t = t;
  s.point = t == 0 ? a : t == 1 ? b : a + t * ab;
  s.distance_squared = length2(p - s.point);
  return s;
}

// One side (from corner i to corner i+1 of a, b, c) as a triangle point: an edge region, or
// the corner region when the segment point is one of its ends.
TrianglePoint from_side(const SegmentPoint& s, int side) {
  static constexpr TriangleRegion kEdges[] = {TriangleRegion::EdgeAB, TriangleRegion::EdgeBC,
                                              TriangleRegion::EdgeCA};
  static constexpr TriangleRegion kCorners[] = {TriangleRegion::VertexA, TriangleRegion::VertexB,
                                                TriangleRegion::VertexC};
  TrianglePoint q;
  q.point = s.point;
  q.distance_squared = s.distance_squared;
  const int from = side, to = (side + 1) % 3;
  q.barycentric = glm::dvec3(0.0);
  q.barycentric[from] = 1 - s.t;
  q.barycentric[to] = s.t;
  q.region = s.t == 0 ? kCorners[from] : s.t == 1 ? kCorners[to] : kEdges[side];
  return q;
}

// A zero-area triangle is the union of its sides: the best of the three.
TrianglePoint degenerate_point(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c) {
  const glm::dvec3 corners[] = {a, b, c};
  TrianglePoint best;
  for (int side = 0; side < 3; ++side) {
    const SegmentPoint s = segment_point(p, corners[side], corners[(side + 1) % 3]);
    if (side == 0 || s.distance_squared < best.distance_squared) best = from_side(s, side);
  }
  return best;
}

TrianglePoint corner(const glm::dvec3& p, const glm::dvec3& x, int i) {
  static constexpr TriangleRegion kCorners[] = {TriangleRegion::VertexA, TriangleRegion::VertexB,
                                                TriangleRegion::VertexC};
  TrianglePoint q;
  q.point = x;
  q.barycentric = glm::dvec3(0.0);
  q.barycentric[i] = 1;
  q.region = kCorners[i];
  q.distance_squared = length2(p - x);
  return q;
}

// Inside the face region: snap a weight that rounding left just above 0 onto its edge.
TrianglePoint face_point(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                         const glm::dvec3& c, double va, double vb, double vc) {
  const double denom = va + vb + vc;
  const double v = vb / denom, w = vc / denom, u = 1 - v - w;
  const glm::dvec3 corners[] = {a, b, c};
  const double weights[] = {u, v, w};
  for (int i = 0; i < 3; ++i) {  // weight i ~ 0: the side opposite corner i
    if (weights[i] < kSnap) {
      const int side = (i + 1) % 3;
      return from_side(segment_point(p, corners[side], corners[(side + 1) % 3]), side);
    }
  }
  TrianglePoint q;
  q.point = u * a + v * b + w * c;
  q.barycentric = {u, v, w};
  q.region = TriangleRegion::Face;
  q.distance_squared = length2(p - q.point);
  return q;
}

}  // namespace

const char* to_string(TriangleRegion region) {
  switch (region) {
    case TriangleRegion::Face: return "face";
    case TriangleRegion::EdgeAB: return "edge ab";
    case TriangleRegion::EdgeBC: return "edge bc";
    case TriangleRegion::EdgeCA: return "edge ca";
    case TriangleRegion::VertexA: return "vertex a";
    case TriangleRegion::VertexB: return "vertex b";
    case TriangleRegion::VertexC: return "vertex c";
  }
  return "unknown";
}

bool is_degenerate_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double longest2 = std::max({length2(b - a), length2(c - b), length2(a - c)});
  return glm::length(glm::cross(b - a, c - a)) <= kDegenerate * longest2;
}

SegmentPoint closest_point_on_segment(const glm::dvec3& p, const glm::dvec3& a,
                                      const glm::dvec3& b) {
  if (!is_finite(p) || !is_finite(a) || !is_finite(b))
    throw InvalidInput("closest_point_on_segment: a coordinate is not finite");
  return segment_point(p, a, b);
}

TrianglePoint closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                        const glm::dvec3& b, const glm::dvec3& c) {
  if (!is_finite(p) || !is_finite(a) || !is_finite(b) || !is_finite(c))
    throw InvalidInput("closest_point_on_triangle: a coordinate is not finite");
  return closest_point_on_triangle_unchecked(p, a, b, c);
}

TrianglePoint closest_point_on_triangle_unchecked(const glm::dvec3& p, const glm::dvec3& a,
                                                  const glm::dvec3& b, const glm::dvec3& c) {
  if (is_degenerate_triangle(a, b, c)) return degenerate_point(p, a, b, c);
  return closest_point_on_proper_triangle(p, a, b, c);
}

TrianglePoint closest_point_on_proper_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                               const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return corner(p, a, 0);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return corner(p, b, 1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return from_side(segment_point(p, a, b), 0);
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return corner(p, c, 2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return from_side(segment_point(p, c, a), 2);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return from_side(segment_point(p, b, c), 1);
  return face_point(p, a, b, c, va, vb, vc);
}

double distance_squared_to_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                    const glm::dvec3& c) {
  return closest_point_on_triangle_unchecked(p, a, b, c).distance_squared;
}

}  // namespace dgp::query
