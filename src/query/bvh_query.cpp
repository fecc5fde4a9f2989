// Queries on the BVH. Nearest point: depth first, nearer child first, pruning every box
// farther than the best distance so far (a box at exactly that distance is still opened,
// so that ties go to the smaller triangle index whatever the tree). Rays: slab tests on
// the boxes with the reciprocal direction, the interval shrinking to the best hit so far.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "mesh/errors.h"
#include "query/bvh.h"

namespace dgp::query {
namespace {

// Boxes are opened up to this relative slack beyond the best distance (or ray parameter)
// so far: a triangle lying in a box's face can round a few ulps below the box's own
// distance, and must still be found, as the naive loop over all triangles finds it.
constexpr double kSlack = 1e-12;

// Every split keeps at least a quarter on each side (bvh.cpp), so 2^31 triangles in leaves
// of 4 make at most log(2^29) / log(4/3) < 70 levels; a ray walk pushes two per level.
constexpr int kStackSize = 160;

double box_distance_squared(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - p[k], above = p[k] - hi[k];
    const double d = below > 0 ? below : above > 0 ? above : 0.0;
    d2 += d * d;
  }
  return d2;
}

// The parameter interval [t0, t1] of the ray inside the box, empty when t0 > t1.
struct Slab {
  glm::dvec3 origin, inverse;
  bool hit(const glm::dvec3& lo, const glm::dvec3& hi, double t_min, double t_max,
           double& t_enter) const {
    double t0 = t_min, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      double near = (lo[k] - origin[k]) * inverse[k], far = (hi[k] - origin[k]) * inverse[k];
      if (near > far) std::swap(near, far);
      // A zero direction component gives +-inf, or NaN when the origin is on the slab:
      // NaN compares false, which keeps the interval as it was (the origin is inside).
      t0 = near > t0 ? near : t0;
      t1 = far < t1 ? far : t1;
    }
    t_enter = t0;
    return t0 <= t1 + kSlack * std::abs(t1);  // slack: see kSlack
  }
};

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A ray (nearly) inside the plane of a triangle whose box it enters: Möller–Trumbore calls
// it parallel and reports no hit, but the ray may run across the triangle, so a parity
// count through it cannot be trusted.
bool grazes(const Ray& ray, const Triangle& t) {
  const glm::dvec3 n = glm::cross(t.b - t.a, t.c - t.a);
  const double n_length = glm::length(n), d_length = glm::length(ray.direction);
  if (std::abs(glm::dot(n, ray.direction)) > 1e-6 * n_length * d_length) return false;
  const double size = glm::length(t.b - t.a) + glm::length(t.c - t.a);
  return std::abs(glm::dot(ray.origin - t.a, n)) <= 1e-9 * size * n_length;
}

}  // namespace

NearestHit TriangleBvh::nearest_hit(const glm::dvec3& p, std::uint32_t slot) const {
  const Triangle& t = triangles_[slot];
  const TrianglePoint q = degenerate_[slot] ? closest_point_on_triangle_unchecked(p, t.a, t.b, t.c)
                                            : closest_point_on_proper_triangle(p, t.a, t.b, t.c);
  return {q.point, std::sqrt(q.distance_squared), original_[slot], t.face, q.barycentric, q.region};
}

NearestHit TriangleBvh::closest_point(const glm::dvec3& p) const {
  if (empty()) throw InvalidInput("TriangleBvh::closest_point: the BVH has no triangles");
  if (!is_finite(p)) throw InvalidInput("TriangleBvh::closest_point: the point is not finite");
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_slot = 0;
  struct Entry {
    std::uint32_t node;
    double d2;
  } stack[kStackSize];
  int top = 0;
  std::uint32_t node = 0;
  while (true) {
    const Node& n = nodes_[node];
    if (n.count > 0) {
      for (std::uint32_t s = n.index; s < n.index + n.count; ++s) {
        const Triangle& t = triangles_[s];
        const double d2 =
            degenerate_[s] ? closest_point_on_triangle_unchecked(p, t.a, t.b, t.c).distance_squared
                           : closest_point_on_proper_triangle(p, t.a, t.b, t.c).distance_squared;
        if (d2 < best || (d2 == best && original_[s] < original_[best_slot]))
          best = d2, best_slot = s;
      }
    } else {
      const std::uint32_t left = node + 1, right = n.index;
      const double dl = box_distance_squared(p, nodes_[left].lo, nodes_[left].hi);
      const double dr = box_distance_squared(p, nodes_[right].lo, nodes_[right].hi);
      const bool left_first = dl <= dr;
      const double d_near = left_first ? dl : dr, d_far = left_first ? dr : dl;
      const double limit = best * (1 + kSlack);
      if (d_near <= limit) {  // d_far >= d_near: nothing to do for either otherwise
        if (d_far <= limit) stack[top++] = {left_first ? right : left, d_far};
        node = left_first ? left : right;
        continue;
      }
    }
    while (top > 0 && stack[top - 1].d2 > best * (1 + kSlack)) --top;  // pruned since it was pushed
    if (top == 0) break;
    node = stack[--top].node;
  }
  return nearest_hit(p, best_slot);
}

// Visits every leaf triangle whose box the ray enters within [t_min, t_max], nearer boxes
// first; on(slot, t_max) may shrink t_max and returns true to stop the walk.
template <class OnTriangle>
void TriangleBvh::walk_ray(const Ray& ray, double& t_max, OnTriangle&& on) const {
  if (empty()) return;
  const Slab slab{ray.origin, 1.0 / ray.direction};
  double t_enter = 0;
  if (!slab.hit(nodes_[0].lo, nodes_[0].hi, ray.t_min, t_max, t_enter)) return;
  struct Entry {
    std::uint32_t node;
    double t;
  } stack[kStackSize];
  int top = 0;
  stack[top++] = {0, t_enter};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.t > t_max + kSlack * std::abs(t_max)) continue;
    const Node& n = nodes_[entry.node];
    if (n.count > 0) {
      for (std::uint32_t s = n.index; s < n.index + n.count; ++s)
        if (on(s, t_max)) return;
      continue;
    }
    const std::uint32_t left = entry.node + 1, right = n.index;
    double tl = 0, tr = 0;
    const bool hit_left = slab.hit(nodes_[left].lo, nodes_[left].hi, ray.t_min, t_max, tl);
    const bool hit_right = slab.hit(nodes_[right].lo, nodes_[right].hi, ray.t_min, t_max, tr);
    // Push the farther child first so the nearer one is popped next.
    if (hit_left && hit_right) {
      const bool left_first = tl <= tr;
      stack[top++] = left_first ? Entry{right, tr} : Entry{left, tl};
      stack[top++] = left_first ? Entry{left, tl} : Entry{right, tr};
    } else if (hit_left) {
      stack[top++] = {left, tl};
    } else if (hit_right) {
      stack[top++] = {right, tr};
    }
  }
}

std::optional<RayHit> TriangleBvh::first_hit(const Ray& input) const {
  const Ray ray = checked_ray(input, "TriangleBvh::first_hit");
  std::optional<RayHit> best;
  double t_max = ray.t_max;
  walk_ray(ray, t_max, [&](std::uint32_t s, double& limit) {
    const Triangle& t = triangles_[s];
    Ray bounded = ray;
    bounded.t_max = limit;
    const auto hit = intersect_ray_triangle(bounded, t.a, t.b, t.c);
    if (hit &&
        (!best || hit->t < best->t || (hit->t == best->t && original_[s] < best->triangle))) {
      best = RayHit{hit->t, ray.at(hit->t), original_[s], t.face, hit->u, hit->v};
      limit = hit->t;
    }
    return false;
  });
  return best;
}

bool TriangleBvh::any_hit(const Ray& input) const {
  const Ray ray = checked_ray(input, "TriangleBvh::any_hit");
  bool found = false;
  double t_max = ray.t_max;
  walk_ray(ray, t_max, [&](std::uint32_t s, double&) {
    const Triangle& t = triangles_[s];
    found = intersect_ray_triangle(ray, t.a, t.b, t.c).has_value();
    return found;
  });
  return found;
}

CrossingCount TriangleBvh::count_crossings(const Ray& input) const {
  const Ray ray = checked_ray(input, "TriangleBvh::count_crossings");
  CrossingCount count;
  double t_max = ray.t_max;
  const double on_surface = 1e-12;  // t below this (times |direction|): the ray starts on it
  walk_ray(ray, t_max, [&](std::uint32_t s, double&) {
    const Triangle& t = triangles_[s];
    if (degenerate_[s]) return false;  // zero area: crossing it changes nothing
    const auto hit = intersect_ray_triangle(ray, t.a, t.b, t.c);
    if (hit) {
      ++count.crossings;
      if (hit->is_near_edge) count.is_reliable = false;
      if (hit->t <= ray.t_min + on_surface) count.starts_on_surface = true;
    } else if (grazes(ray, t)) {
      count.is_reliable = false;
    }
    return false;
  });
  return count;
}

}  // namespace dgp::query
