#pragma once
// Rays and the Möller–Trumbore ray-triangle test.
//
// Example:
//   Ray ray{origin, direction};
//   if (auto hit = intersect_ray_triangle(ray, a, b, c)) point = ray.at(hit->t);

#include <limits>
#include <optional>

#include <glm/vec3.hpp>

namespace dgp::query {

// origin + t direction for t in [t_min, t_max]; direction need not be unit length.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0, 0, 1};
  double t_min = 0;
  double t_max = std::numeric_limits<double>::infinity();

  glm::dvec3 at(double t) const { return origin + t * direction; }
};

struct RayTriangleHit {
  double t = 0;  // ray parameter of the hit
  double u = 0;  // weight of b: hit = (1 - u - v) a + u b + v c
  double v = 0;  // weight of c
  // The hit is within 1e-9 (in barycentric terms) of an edge, or the ray nearly grazes the
  // triangle's plane: a parity count through this hit is not to be trusted.
  bool is_near_edge = false;
};

// Möller–Trumbore: the hit of `ray` with triangle (a, b, c), edges and corners included, or
// nullopt when it misses, runs parallel to the plane, or the triangle has zero area. Either
// side of the triangle is hit. Assumes finite input (see checked_ray) [O(1)].
std::optional<RayTriangleHit> intersect_ray_triangle(const Ray& ray, const glm::dvec3& a,
                                                     const glm::dvec3& b, const glm::dvec3& c);

// `ray`, after checking it. \throw InvalidInput naming `function` for a non-finite origin or
// direction, a zero direction, a NaN bound or t_min > t_max [O(1)].
Ray checked_ray(const Ray& ray, const char* function);

}  // namespace dgp::query
