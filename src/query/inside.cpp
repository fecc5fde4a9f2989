// Inside/outside. Ray parity is exact when every crossing is a clean one through a face's
// interior; the crossing count says when it is not, and the winding number (slow but with
// no special cases) takes over then.
#include "query/inside.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "mesh/errors.h"
#include "mesh/geometry.h"

namespace dgp::query {
namespace {

// Directions with no simple ratio between components, so a ray rarely runs along a grid
// line or a mesh edge.
constexpr glm::dvec3 kDirections[] = {
    {0.5773502691896258, 0.6132616875182228, 0.5393446629166316},
    {-0.7071067811865476, 0.3090169943749474, 0.6360098247570689},
    {0.2588190451025208, -0.8191520442889918, -0.5118776609735443}};

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

double winding_number(const std::vector<Triangle>& triangles, const glm::dvec3& p) {
  if (!is_finite(p)) throw InvalidInput("winding_number: the point is not finite");
  double sum = 0;
  for (const Triangle& t : triangles) {
    const glm::dvec3 a = t.a - p, b = t.b - p, c = t.c - p;
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double numerator = glm::dot(a, glm::cross(b, c));
    const double denominator =
        la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
    sum += 2 * std::atan2(numerator, denominator);
  }
  return sum / (4 * std::numbers::pi);
}

InsideTest::InsideTest(const Mesh& mesh) {
  if (mesh.n_faces() == 0) throw InvalidInput("InsideTest: the mesh has no faces");
  for (Halfedge h : mesh.halfedges())
    if (h.is_boundary())
      throw InvalidInput("InsideTest: the mesh is not closed (" + to_string(h) +
                         " is on the boundary)");
  triangles_ = mesh_triangles(mesh);
  bvh_ = TriangleBvh(triangles_);
  surface_tolerance_ = 1e-12 * bounding_box(mesh).diagonal();
}

bool InsideTest::contains(const glm::dvec3& p) const {
  if (!is_finite(p)) throw InvalidInput("InsideTest::contains: the point is not finite");
  // On the surface, parity and winding number are both undecided: settle it first.
  if (bvh_.closest_point(p).distance <= surface_tolerance_) return true;
  int odd = 0, reliable = 0;
  for (const glm::dvec3& direction : kDirections) {
    const CrossingCount count = bvh_.count_crossings({p, direction});
    if (count.starts_on_surface) return true;
    if (!count.is_reliable) break;
    ++reliable;
    odd += count.crossings % 2 == 1 ? 1 : 0;
  }
  if (reliable == 3 && (odd == 0 || odd == 3)) return odd == 3;
  ++fallbacks_;
  return winding_number(triangles_, p) > 0.5;
}

}  // namespace dgp::query
