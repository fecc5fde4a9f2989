#pragma once
// Exact triangle-triangle intersection (Guigue and Devillers, "Fast and robust triangle-
// triangle overlap test using orientation predicates", JGT 2003) on the exact predicates of
// predicates.h: every decision is the sign of an orient3d or orient2d, so the answer is
// right for all finite inputs, including the degenerate ones.
//   - Triangles are closed: touching at a point or along a segment counts as intersecting.
//   - Coplanar triangles are decided exactly by 2D tests on the projection that drops the
//     largest coordinate of the normal (a projection that keeps orientations exact).
//   - A degenerate (zero-area: collinear or repeated corners) triangle is the union of its
//     three sides; a triangle whose corners coincide is that point.
//
// Example:
//   if (triangles_intersect(p0, p1, p2, q0, q1, q2)) ...

#include <glm/vec3.hpp>

namespace dgp::query {

// Whether closed triangles (p0,p1,p2) and (q0,q1,q2) share at least one point. Exact.
// The caller passes finite coordinates [O(1)].
bool triangles_intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         const glm::dvec3& q0, const glm::dvec3& q1, const glm::dvec3& q2);

// Whether closed segment s0-s1 (a point when s0 == s1) and closed triangle (a, b, c) share a
// point. Exact; the building block of the degenerate cases [O(1)].
bool segment_intersects_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                 const glm::dvec3& b, const glm::dvec3& c);

// Whether triangle (a, b, c) has zero area exactly: its corners are collinear or coincide.
bool is_collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// The two tests above for callers that already know which triangles have zero area (the
// mesh queries decide it once per face): `p_flat` / `flat` must equal is_collinear's answer.
bool triangles_intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         bool p_flat, const glm::dvec3& q0, const glm::dvec3& q1,
                         const glm::dvec3& q2, bool q_flat);
bool segment_intersects_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const glm::dvec3& a,
                                 const glm::dvec3& b, const glm::dvec3& c, bool flat);

// Proper triangles (v, a, b) and (v, c, d) sharing corner v: whether side c-d meets the
// first triangle or side a-b the second. The same answer as the two
// segment_intersects_triangle calls, with fewer exact predicates when the triangles are
// coplanar [O(1)].
bool opposite_sides_meet(const glm::dvec3& v, const glm::dvec3& a, const glm::dvec3& b,
                         const glm::dvec3& c, const glm::dvec3& d);

}  // namespace dgp::query
