#pragma once
// Exact orientation predicates on doubles: the sign is right for every finite input.
// A floating-point filter with a static-plus-dynamic error bound (Shewchuk's "orient3d"
// first-stage bound, Robust Adaptive Floating-Point Geometric Predicates, 1997) answers
// almost every call; only when the determinant lies within the bound is it recomputed in
// exact rational arithmetic (GMP's mpq_class), where doubles convert without rounding.
//
// Example:
//   if (orient3d(a, b, c, d) > 0) ...  // d on the side (b - a) x (c - a) points to

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace dgp::query {

// The sign (-1, 0, +1) of det[b - a, c - a, d - a]: +1 when d lies on the side of the plane
// (a, b, c) that (b - a) x (c - a) points to, 0 when the four points are coplanar. The
// caller passes finite coordinates (checked at the mesh boundary) [O(1), exact].
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// The sign of det[b - a, c - a]: +1 when a, b, c turn counter-clockwise, 0 when collinear.
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// How many calls fell through the filter to exact arithmetic (for tests and benchmarks).
unsigned long long exact_fallback_count();

}  // namespace dgp::query
