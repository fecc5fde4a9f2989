// Guigue and Devillers' test: each triangle is first classified against the other's plane
// (orient3d); if neither is strictly on one side, the triangles are permuted so that one
// corner of each lies alone on its side, and the two intervals the triangles cut on the line
// of the planes' intersection overlap exactly when two more orient3d signs allow it. Equal
// signs are resolved as in the paper so that touching counts. Coplanar proper triangles and
// degenerate ones are handled by segment tests (below), every one of them exact.
#include "query/triangle_intersection.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "query/predicates.h"

namespace dgp::query {
namespace {

glm::dvec2 drop_axis(const glm::dvec3& p, int axis) {
  if (axis == 0) return {p.y, p.z};
  if (axis == 1) return {p.z, p.x};
  return {p.x, p.y};
}

// Closed 2D segments a-b and c-d (either may be a point) share a point.
bool segments_meet_2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                      const glm::dvec2& d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 > 0 || o3 * o4 > 0) return false;
  if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
  // All four collinear: the segments overlap exactly when their boxes do.
  auto overlap = [](double a0, double a1, double b0, double b1) {
    return std::fmax(std::fmin(a0, a1), std::fmin(b0, b1)) <=
           std::fmin(std::fmax(a0, a1), std::fmax(b0, b1));
  };
  return overlap(a.x, b.x, c.x, d.x) && overlap(a.y, b.y, c.y, d.y);
}

// Point p in the closed 2D triangle (a, b, c) of nonzero area.
bool point_in_triangle_2d(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                          const glm::dvec2& c) {
  const int s = orient2d(a, b, c);
  return orient2d(a, b, p) * s >= 0 && orient2d(b, c, p) * s >= 0 && orient2d(c, a, p) * s >= 0;
}

// Closed 3D segments share a point: coplanar, and their projections meet on all three
// coordinate planes (one of which is one-to-one on a plane holding both, so it decides).
bool segments_meet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d) {
  if (orient3d(a, b, c, d) != 0) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (!segments_meet_2d(drop_axis(a, axis), drop_axis(b, axis), drop_axis(c, axis),
                          drop_axis(d, axis)))
      return false;
  return true;
}

// The coordinate axis whose projection keeps the proper triangle (a, b, c) of nonzero area,
// preferring the largest normal component (the best-conditioned one).
int projection_axis(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::abs(glm::cross(b - a, c - a));
  int order[3] = {0, 1, 2};
  if (n[order[1]] > n[order[0]]) std::swap(order[0], order[1]);
  if (n[order[2]] > n[order[0]]) std::swap(order[0], order[2]);
  for (int axis : order)
    if (orient2d(drop_axis(a, axis), drop_axis(b, axis), drop_axis(c, axis)) != 0) return axis;
  return order[0];  // unreachable for a proper triangle
}

// Closed segment s0-s1 lying in the plane of proper triangle (a, b, c) meets it.
bool coplanar_segment_meets_triangle(const glm::dvec3& s0, const glm::dvec3& s1,
                                     const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  const int axis = projection_axis(a, b, c);
  const glm::dvec2 p = drop_axis(s0, axis), q = drop_axis(s1, axis);
  const glm::dvec2 a2 = drop_axis(a, axis), b2 = drop_axis(b, axis), c2 = drop_axis(c, axis);
  return point_in_triangle_2d(p, a2, b2, c2) || segments_meet_2d(p, q, a2, b2) ||
         segments_meet_2d(p, q, b2, c2) || segments_meet_2d(p, q, c2, a2);
}

// The same with the sides of s0 and s1 (orient3d(a, b, c, s)) already known.
bool proper_segment_meets_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                   const glm::dvec3& b, const glm::dvec3& c, int side0, int side1) {
  if (side0 * side1 > 0) return false;
  if (side0 == 0 && side1 == 0) return coplanar_segment_meets_triangle(s0, s1, a, b, c);
  if (s0 == s1) return coplanar_segment_meets_triangle(s0, s1, a, b, c);
  // The line s0-s1 crosses the plane inside the segment; it meets the closed triangle when
  // it passes no edge on the wrong side.
  const int e0 = orient3d(s0, s1, a, b), e1 = orient3d(s0, s1, b, c), e2 = orient3d(s0, s1, c, a);
  return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

bool proper_segment_meets_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                   const glm::dvec3& b, const glm::dvec3& c) {
  return proper_segment_meets_triangle(s0, s1, a, b, c, orient3d(a, b, c, s0),
                                       orient3d(a, b, c, s1));
}

// Proper coplanar triangles overlap: an edge of one meets the other (which covers a corner
// of one inside the other as well).
bool coplanar_triangles_meet(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                             const glm::dvec3& q0, const glm::dvec3& q1, const glm::dvec3& q2) {
  return coplanar_segment_meets_triangle(p0, p1, q0, q1, q2) ||
         coplanar_segment_meets_triangle(p1, p2, q0, q1, q2) ||
         coplanar_segment_meets_triangle(p2, p0, q0, q1, q2) ||
         coplanar_segment_meets_triangle(q0, q1, p0, p1, p2);
}

// The interval test once p1 (resp. p2) is alone on its side of the other plane, both
// triangles permuted as in the paper.
bool intervals_overlap(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& r1,
                       const glm::dvec3& p2, const glm::dvec3& q2, const glm::dvec3& r2) {
  return orient3d(q1, p2, p1, q2) <= 0 && orient3d(p1, p2, r1, r2) <= 0;
}

// Triangle 2 permuted so that p2 is alone on its side of triangle 1's plane (dp2, dq2, dr2:
// the sides of p2, q2, r2), then the interval test.
bool tri_tri_3d(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& r1,
                const glm::dvec3& p2, const glm::dvec3& q2, const glm::dvec3& r2, int dp2, int dq2,
                int dr2) {
  if (dp2 > 0) {
    if (dq2 > 0) return intervals_overlap(p1, r1, q1, r2, p2, q2);
    if (dr2 > 0) return intervals_overlap(p1, r1, q1, q2, r2, p2);
    return intervals_overlap(p1, q1, r1, p2, q2, r2);
  }
  if (dp2 < 0) {
    if (dq2 < 0) return intervals_overlap(p1, q1, r1, r2, p2, q2);
    if (dr2 < 0) return intervals_overlap(p1, q1, r1, q2, r2, p2);
    return intervals_overlap(p1, r1, q1, p2, q2, r2);
  }
  if (dq2 < 0) {
    if (dr2 >= 0) return intervals_overlap(p1, r1, q1, q2, r2, p2);
    return intervals_overlap(p1, q1, r1, p2, q2, r2);
  }
  if (dq2 > 0) {
    if (dr2 > 0) return intervals_overlap(p1, r1, q1, p2, q2, r2);
    return intervals_overlap(p1, q1, r1, q2, r2, p2);
  }
  if (dr2 > 0) return intervals_overlap(p1, q1, r1, r2, p2, q2);
  if (dr2 < 0) return intervals_overlap(p1, r1, q1, r2, p2, q2);
  return coplanar_triangles_meet(p1, q1, r1, p2, q2, r2);  // not reached for proper triangles
}

bool proper_triangles_meet(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& r1,
                           const glm::dvec3& p2, const glm::dvec3& q2, const glm::dvec3& r2) {
  const int dp1 = orient3d(p2, q2, r2, p1), dq1 = orient3d(p2, q2, r2, q1),
            dr1 = orient3d(p2, q2, r2, r1);
  if (dp1 * dq1 > 0 && dp1 * dr1 > 0) return false;
  // Triangle 1 in triangle 2's plane: so is 2 in 1's (no need for three more exact zeros).
  if (dp1 == 0 && dq1 == 0 && dr1 == 0) return coplanar_triangles_meet(p1, q1, r1, p2, q2, r2);
  const int dp2 = orient3d(p1, q1, r1, p2), dq2 = orient3d(p1, q1, r1, q2),
            dr2 = orient3d(p1, q1, r1, r2);
  if (dp2 * dq2 > 0 && dp2 * dr2 > 0) return false;
  // Triangle 1 permuted so that p1 is alone on its side of triangle 2's plane.
  if (dp1 > 0) {
    if (dq1 > 0) return tri_tri_3d(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2);
    if (dr1 > 0) return tri_tri_3d(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2);
    return tri_tri_3d(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2);
  }
  if (dp1 < 0) {
    if (dq1 < 0) return tri_tri_3d(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2);
    if (dr1 < 0) return tri_tri_3d(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2);
    return tri_tri_3d(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2);
  }
  if (dq1 < 0) {
    if (dr1 >= 0) return tri_tri_3d(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2);
    return tri_tri_3d(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2);
  }
  if (dq1 > 0) {
    if (dr1 > 0) return tri_tri_3d(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2);
    return tri_tri_3d(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2);
  }
  if (dr1 > 0) return tri_tri_3d(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2);
  if (dr1 < 0) return tri_tri_3d(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2);
  return coplanar_triangles_meet(p1, q1, r1, p2, q2, r2);
}

// Segment s vs the union of the sides of degenerate triangle (a, b, c).
bool segment_meets_sides(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                         const glm::dvec3& b, const glm::dvec3& c) {
  return segments_meet(s0, s1, a, b) || segments_meet(s0, s1, b, c) || segments_meet(s0, s1, c, a);
}

}  // namespace

bool is_collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d(drop_axis(a, axis), drop_axis(b, axis), drop_axis(c, axis)) != 0) return false;
  return true;
}

bool segment_intersects_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                 const glm::dvec3& b, const glm::dvec3& c) {
  return segment_intersects_triangle(s0, s1, a, b, c, is_collinear(a, b, c));
}

bool segment_intersects_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                 const glm::dvec3& b, const glm::dvec3& c, bool flat) {
  if (flat) return segment_meets_sides(s0, s1, a, b, c);
  return proper_segment_meets_triangle(s0, s1, a, b, c);
}

bool opposite_sides_meet(const glm::dvec3& v, const glm::dvec3& a, const glm::dvec3& b,
                         const glm::dvec3& c, const glm::dvec3& d) {
  const int side_c = orient3d(v, a, b, c), side_d = orient3d(v, a, b, d);
  // In one plane, a and b lie in the plane of (v, c, d) too: their sides are zero.
  if (side_c == 0 && side_d == 0)
    return coplanar_segment_meets_triangle(c, d, v, a, b) ||
           coplanar_segment_meets_triangle(a, b, v, c, d);
  // Both corners strictly on one side (the common case) rejects without a call.
  if (side_c * side_d <= 0 && proper_segment_meets_triangle(c, d, v, a, b, side_c, side_d))
    return true;
  const int side_a = orient3d(v, c, d, a), side_b = orient3d(v, c, d, b);
  return side_a * side_b <= 0 && proper_segment_meets_triangle(a, b, v, c, d, side_a, side_b);
}

bool triangles_intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         const glm::dvec3& q0, const glm::dvec3& q1, const glm::dvec3& q2) {
  return triangles_intersect(p0, p1, p2, is_collinear(p0, p1, p2), q0, q1, q2,
                             is_collinear(q0, q1, q2));
}

bool triangles_intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         bool p_flat, const glm::dvec3& q0, const glm::dvec3& q1,
                         const glm::dvec3& q2, bool q_flat) {
  if (!p_flat && !q_flat) return proper_triangles_meet(p0, p1, p2, q0, q1, q2);
  // A degenerate triangle is the union of its sides.
  if (p_flat)
    return segment_intersects_triangle(p0, p1, q0, q1, q2) ||
           segment_intersects_triangle(p1, p2, q0, q1, q2) ||
           segment_intersects_triangle(p2, p0, q0, q1, q2);
  return segment_intersects_triangle(q0, q1, p0, p1, p2) ||
         segment_intersects_triangle(q1, q2, p0, p1, p2) ||
         segment_intersects_triangle(q2, q0, p0, p1, p2);
}

}  // namespace dgp::query
