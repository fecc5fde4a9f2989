#include "query/witness_point.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "query/closest_point.h"

namespace dgp::query {
namespace {

struct Candidate {
  glm::dvec3 on_first{0.0}, on_second{0.0};
  double distance_squared = INFINITY;
  void offer(const glm::dvec3& x, const glm::dvec3& y) {
    const glm::dvec3 d = x - y;
    const double d2 = glm::dot(d, d);
    if (d2 < distance_squared) on_first = x, on_second = y, distance_squared = d2;
  }
  glm::dvec3 midpoint() const { return 0.5 * (on_first + on_second); }
};

// The closest points of segments p0-p1 and q0-q1 (Ericson, Real-Time Collision Detection,
// 5.1.9), degenerate segments included.
void offer_segment_pair(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                        const glm::dvec3& q1, Candidate& best) {
  const glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) {
    s = t = 0;
  } else if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0)
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1)
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  if (!std::isfinite(s) || !std::isfinite(t)) s = t = 0;
  best.offer(p0 + s * d1, q0 + t * d2);
}

void offer_point_triangle(const glm::dvec3& p, const TriangleCorners& t, Candidate& best) {
  best.offer(p, closest_point_on_triangle_unchecked(p, t[0], t[1], t[2]).point);
}

void offer_segment_triangle(const glm::dvec3& s0, const glm::dvec3& s1, const TriangleCorners& t,
                            Candidate& best) {
  offer_point_triangle(s0, t, best);
  offer_point_triangle(s1, t, best);
  const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
  const double d0 = glm::dot(s0 - t[0], n), d1 = glm::dot(s1 - t[0], n);
  if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0))
    offer_point_triangle(s0 + (d0 / (d0 - d1)) * (s1 - s0), t, best);
  for (int i = 0; i < 3; ++i) offer_segment_pair(s0, s1, t[i], t[(i + 1) % 3], best);
}

}  // namespace

glm::dvec3 witness_point(const TriangleCorners& s, const TriangleCorners& t) {
  Candidate best;
  for (int i = 0; i < 3; ++i) {
    offer_segment_triangle(s[i], s[(i + 1) % 3], t, best);
    offer_segment_triangle(t[i], t[(i + 1) % 3], s, best);
  }
  return best.midpoint();
}

glm::dvec3 witness_point(const glm::dvec3& s0, const glm::dvec3& s1, const TriangleCorners& t) {
  Candidate best;
  offer_segment_triangle(s0, s1, t, best);
  return best.midpoint();
}

glm::dvec3 folded_witness_point(const glm::dvec3& e0, const glm::dvec3& e1, const glm::dvec3& a,
                                const glm::dvec3& b) {
  // Walk from the edge's midpoint towards a; triangle (e0, e1, a) holds the whole walk and
  // (e0, e1, b) its start, up to where it crosses side e0-b or e1-b. Stop halfway there.
  const glm::dvec3 m = 0.5 * (e0 + e1);
  const glm::dvec3 n = glm::cross(e1 - e0, a - e0);
  double stop = 1;
  for (const glm::dvec3& corner : {e0, e1}) {
    auto side = [&](const glm::dvec3& x) {
      return glm::dot(glm::cross(b - corner, x - corner), n);
    };
    const double at_m = side(m), at_a = side(a);
    if ((at_m < 0) != (at_a < 0) && at_m != at_a) stop = std::min(stop, at_m / (at_m - at_a));
  }
  const glm::dvec3 p = m + (0.5 * std::clamp(stop, 0.0, 1.0)) * (a - m);
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) ? p : m;
}

}  // namespace dgp::query
