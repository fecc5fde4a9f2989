// Möller–Trumbore solves origin + t d = a + u (b - a) + v (c - a) by Cramer's rule with
// two cross products reused for u, v and t; the determinant is the volume spanned by d and
// the two sides, so it is zero for a ray parallel to the plane and for a flat triangle.
#include "query/ray.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "mesh/errors.h"

namespace dgp::query {
namespace {

// |det| below this fraction of |d| |e1| |e2|: parallel, or a zero-area triangle.
constexpr double kParallel = 1e-12;
// Barycentric margin within which a hit counts as near an edge (for parity counting).
constexpr double kEdgeMargin = 1e-9;
// |det| below this fraction: the ray grazes the plane, a parity count is unreliable.
constexpr double kGrazing = 1e-6;

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::optional<RayTriangleHit> intersect_ray_triangle(const Ray& ray, const glm::dvec3& a,
                                                     const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 pv = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, pv);
  const double scale = glm::length(ray.direction) * glm::length(e1) * glm::length(e2);
  if (!(std::abs(det) > kParallel * scale)) return std::nullopt;
  const double inv = 1.0 / det;
  const glm::dvec3 tv = ray.origin - a;
  const double u = glm::dot(tv, pv) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const glm::dvec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(ray.direction, qv) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = glm::dot(e2, qv) * inv;
  if (t < ray.t_min || t > ray.t_max) return std::nullopt;
  RayTriangleHit hit{t, u, v, false};
  hit.is_near_edge = u < kEdgeMargin || v < kEdgeMargin || 1 - u - v < kEdgeMargin ||
                     std::abs(det) < kGrazing * scale;
  return hit;
}

Ray checked_ray(const Ray& ray, const char* function) {
  const std::string name(function);
  if (!is_finite(ray.origin) || !is_finite(ray.direction))
    throw InvalidInput(name + ": the ray's origin or direction is not finite");
  if (glm::dot(ray.direction, ray.direction) == 0)
    throw InvalidInput(name + ": the ray's direction is zero");
  if (std::isnan(ray.t_min) || std::isnan(ray.t_max) || ray.t_min > ray.t_max)
    throw InvalidInput(name + ": bad ray interval [" + std::to_string(ray.t_min) + ", " +
                       std::to_string(ray.t_max) + "]");
  return ray;
}

}  // namespace dgp::query
