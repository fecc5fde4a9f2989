// Reference solution of A6 §7.1: two closed triangles meet exactly when a side of one meets
// the other (their intersection, a segment or a convex polygon, ends on a side). Each side
// test decides by the signs of orientation determinants in doubles: right whenever those
// are computed exactly (small or dyadic coordinates) or are far from zero; the framework's
// src/query uses exact predicates instead.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "assignment/track.h"
#include "queries_common.h"

namespace dgp::reference {

using glm::dvec2;
using glm::dvec3;

namespace {

int sign(double x) { return (x > 0) - (x < 0); }

// Sign of the volume (b - a, c - a, d - a): > 0 when d is above the plane of a, b, c.
int orient3d(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& d) {
  return sign(glm::dot(glm::cross(b - a, c - a), d - a));
}

int orient2d(const dvec2& a, const dvec2& b, const dvec2& c) {
  return sign((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// p on segment ab, given that the three are collinear.
bool within(const dvec2& p, const dvec2& a, const dvec2& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments pq and ab in a plane.
bool segments_meet_2d(const dvec2& p, const dvec2& q, const dvec2& a, const dvec2& b) {
  const int o1 = orient2d(p, q, a), o2 = orient2d(p, q, b);
  const int o3 = orient2d(a, b, p), o4 = orient2d(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, p, q)) || (o2 == 0 && within(b, p, q)) ||
         (o3 == 0 && within(p, a, b)) || (o4 == 0 && within(q, a, b));
}

// Drops coordinate `axis`.
dvec2 drop(const dvec3& p, int axis) {
  return axis == 0 ? dvec2(p.y, p.z) : axis == 1 ? dvec2(p.z, p.x) : dvec2(p.x, p.y);
}

// Closed segments in space: coplanar, and meeting in each of the three axis projections
// (at least one of them is one-to-one on their plane, or their line).
bool segments_meet(const dvec3& p, const dvec3& q, const dvec3& a, const dvec3& b) {
  if (orient3d(p, q, a, b) != 0) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (!segments_meet_2d(drop(p, axis), drop(q, axis), drop(a, axis), drop(b, axis))) return false;
  return true;
}

bool is_zero_area(const dvec3& a, const dvec3& b, const dvec3& c) {
  const dvec3 n = glm::cross(b - a, c - a);
  return n.x == 0 && n.y == 0 && n.z == 0;
}

// Closed segment pq and a triangle of nonzero area, all in one plane.
bool coplanar_segment_meets(const dvec3& p, const dvec3& q, const dvec3& a, const dvec3& b,
                            const dvec3& c) {
  const dvec3 n = glm::abs(glm::cross(b - a, c - a));
  const int axis = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;  // keeps the area
  const dvec2 p2 = drop(p, axis), q2 = drop(q, axis);
  const dvec2 t[3] = {drop(a, axis), drop(b, axis), drop(c, axis)};
  const int o[3] = {orient2d(t[0], t[1], p2), orient2d(t[1], t[2], p2), orient2d(t[2], t[0], p2)};
  if ((o[0] >= 0 && o[1] >= 0 && o[2] >= 0) || (o[0] <= 0 && o[1] <= 0 && o[2] <= 0))
    return true;  // p is inside
  for (int k = 0; k < 3; ++k)
    if (segments_meet_2d(p2, q2, t[k], t[(k + 1) % 3])) return true;
  return false;
}

// Closed segment pq and closed triangle abc (the union of its sides when of zero area).
bool segment_meets_triangle(const dvec3& p, const dvec3& q, const dvec3& a, const dvec3& b,
                            const dvec3& c) {
  if (is_zero_area(a, b, c))
    return segments_meet(p, q, a, b) || segments_meet(p, q, b, c) || segments_meet(p, q, c, a);
  const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp * sq > 0) return false;  // both strictly on one side
  if (sp == 0 && sq == 0) return coplanar_segment_meets(p, q, a, b, c);
  // pq crosses the plane once: inside when the line pq passes no side the wrong way.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

}  // namespace

bool triangles_intersect(const dvec3& p0, const dvec3& p1, const dvec3& p2, const dvec3& q0,
                         const dvec3& q1, const dvec3& q2) {
  a6::require_finite("triangles_intersect", {p0, p1, p2, q0, q1, q2});
  const dvec3 p[3] = {p0, p1, p2}, q[3] = {q0, q1, q2};
  for (int k = 0; k < 3; ++k) {
    if (segment_meets_triangle(p[k], p[(k + 1) % 3], q0, q1, q2)) return true;
    if (segment_meets_triangle(q[k], q[(k + 1) % 3], p0, p1, p2)) return true;
  }
  return false;
}

}  // namespace dgp::reference
