#pragma once
// Exact orientation predicates on doubles: the sign is right for every finite input.
// A floating-point filter with a static-plus-dynamic error bound (Shewchuk's "orient3d"
// first-stage bound, Robust Adaptive Floating-Point Geometric Predicates, 1997) answers
// almost every call; only when the determinant lies within the bound is it recomputed in
// exact rational arithmetic (GMP's mpq_class), where doubles convert without rounding.
//
// Example:
//   if (orient3d(a, b, c, d) > 0) ...  // d on the side (b - a) x (c - a) points to

#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace dgp::query {

// The sign (-1, 0, +1) of det[b - a, c - a, d - a]: +1 when d lies on the side of the plane
// (a, b, c) that (b - a) x (c - a) points to, 0 when the four points are coplanar. The
// caller passes finite coordinates (checked at the mesh boundary) [O(1), exact].
inline int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                    const glm::dvec3& d);

// The sign of det[b - a, c - a]: +1 when a, b, c turn counter-clockwise, 0 when collinear.
inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// How many calls fell through the filter to exact arithmetic (for tests and benchmarks).
unsigned long long exact_fallback_count();

// The rest of the file: the filters, inline so that inner loops pay no call for the common
// case; the exact stages live in predicates.cpp.
namespace predicates_detail {

inline constexpr double kEpsilon = 0x1p-53;
// Shewchuk's first-stage bounds (3 + 16e)e and (7 + 56e)e rounded up to 4e and 8e: the slack
// (at least 2^-953 once the permanent is at least 2^-900) covers any product's underflow.
inline constexpr double kOrient2dBound = 4.0 * kEpsilon;
inline constexpr double kOrient3dBound = 8.0 * kEpsilon;
inline constexpr double kSmallestTrusted = 0x1p-900;

inline bool filter_decides(double det, double permanent, double bound) {
  return permanent >= kSmallestTrusted && std::fabs(det) > bound * permanent &&
         permanent < HUGE_VAL && std::fabs(det) < HUGE_VAL;
}

int orient3d_beyond_filter(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& d, double permanent);
int orient2d_beyond_filter(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                           double permanent);

}  // namespace predicates_detail

inline int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                    const glm::dvec3& d) {
  using namespace predicates_detail;
  // Shewchuk's form det[a - d, b - d, c - d], which is minus ours.
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  if (filter_decides(det, permanent, kOrient3dBound)) return det < 0 ? 1 : -1;
  return orient3d_beyond_filter(a, b, c, d, permanent);
}

inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  using namespace predicates_detail;
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  const double permanent = std::fabs(left) + std::fabs(right);
  if (filter_decides(det, permanent, kOrient2dBound)) return det > 0 ? 1 : -1;
  return orient2d_beyond_filter(a, b, c, permanent);
}

}  // namespace dgp::query
