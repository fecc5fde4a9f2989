// Reference solutions of A6 §2, §3 and §6. The triangle uses the notes' projection method
// (project onto the plane; inside by three half-plane tests; otherwise the best of the
// three sides), deliberately not the region tests of src/query, so the two check each other.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "assignment/track.h"
#include "queries_common.h"

namespace dgp::reference {
namespace {

ClosestPoint on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec3 q = a + t * ab;
  return {q, glm::length(p - q), kNoIndex};
}

ClosestPoint on_sides(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                      const glm::dvec3& c) {
  ClosestPoint best = on_segment(p, a, b);
  for (const ClosestPoint& side : {on_segment(p, b, c), on_segment(p, c, a)})
    if (side.distance < best.distance) best = side;
  return best;
}

}  // namespace

ClosestPoint closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                       const glm::dvec3& b, const glm::dvec3& c) {
  a6::require_finite("closest_point_on_triangle", {p, a, b, c});
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double longest2 =
      std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  if (glm::length(n) <= 1e-12 * longest2) return on_sides(p, a, b, c);  // zero area
  const glm::dvec3 unit = n / glm::length(n);
  const glm::dvec3 q = p - glm::dot(p - a, unit) * unit;
  const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0 &&
                      glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
                      glm::dot(glm::cross(a - c, q - c), n) >= 0;
  if (inside) return {q, glm::length(p - q), kNoIndex};
  return on_sides(p, a, b, c);
}

ClosestPoint closest_point_on_mesh(const Mesh& mesh, const glm::dvec3& p) {
  a6::require_finite("closest_point_on_mesh", {p});
  a6::require_triangle_mesh("closest_point_on_mesh", mesh);
  ClosestPoint best;
  best.distance = INFINITY;
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = a6::corners(f);
    ClosestPoint q = closest_point_on_triangle(p, a, b, c);
    if (q.distance < best.distance) best = {q.point, q.distance, f.index()};
  }
  return best;
}

std::optional<TriangleHit> ray_triangle_intersect(const glm::dvec3& origin,
                                                  const glm::dvec3& direction, const glm::dvec3& a,
                                                  const glm::dvec3& b, const glm::dvec3& c) {
  a6::require_finite("ray_triangle_intersect", {origin, direction, a, b, c});
  if (glm::dot(direction, direction) == 0)
    throw InvalidInput("ray_triangle_intersect: the direction is zero");
  const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(direction, e2);
  const double det = glm::dot(e1, pv);
  // Parallel to the plane, or a zero-area triangle: det vanishes relative to the sizes.
  if (std::abs(det) <= 1e-12 * glm::length(direction) * glm::length(e1) * glm::length(e2))
    return std::nullopt;
  const glm::dvec3 tv = origin - a, qv = glm::cross(tv, e1);
  const double u = glm::dot(tv, pv) / det, v = glm::dot(direction, qv) / det;
  if (u < 0 || v < 0 || u + v > 1) return std::nullopt;
  const double t = glm::dot(e2, qv) / det;
  if (t < 0) return std::nullopt;
  return TriangleHit{t, u, v};
}

}  // namespace dgp::reference
