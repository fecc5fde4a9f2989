// Protects the closest-point primitives of src/query (closest_point.h): the region found
// for each part of a triangle, agreement with a brute-force dense sampling bound on random
// and degenerate triangles, points exactly on edges and corners, and bad input.
#include "query/closest_point.h"

#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "mesh/errors.h"

using namespace dgp;
using namespace dgp::query;

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
}

glm::dvec3 random_point(std::mt19937_64& rng, double extent) {
  return {uniform(rng, -extent, extent), uniform(rng, -extent, extent),
          uniform(rng, -extent, extent)};
}

// The smallest distance from p to a barycentric grid of n steps per side; every point of
// the triangle is within (longest side) / n of a grid point, which bounds the true minimum.
double dense_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                      const glm::dvec3& c, int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double v = double(i) / n, w = double(j) / n;
      best = std::min(best, glm::length(p - ((1 - v - w) * a + v * b + w * c)));
    }
  return best;
}

// Random triangles, one in four degenerate: collinear, or with a repeated corner.
std::vector<glm::dvec3> random_triangle(std::mt19937_64& rng, int kind) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1);
  switch (kind % 4) {
    case 1: return {a, b, a + uniform(rng, -1, 2) * (b - a)};  // collinear
    case 2: return {a, a, b};                                  // repeated corner
    case 3: return {a, a, a};                                  // a point
    default: return {a, b, random_point(rng, 1)};
  }
}

}  // namespace

TEST_CASE("closest point on a segment", "[query][closest]") {
  const glm::dvec3 a(0, 0, 0), b(2, 0, 0);
  SECTION("inside, before and after") {
    CHECK(closest_point_on_segment({1, 1, 0}, a, b).t == Approx(0.5));
    CHECK(closest_point_on_segment({1, 1, 0}, a, b).distance_squared == Approx(1));
    CHECK(closest_point_on_segment({-3, 1, 0}, a, b).t == 0);
    CHECK(closest_point_on_segment({5, 0, 0}, a, b).point == b);
  }
  SECTION("a zero-length segment is its point") {
    const SegmentPoint s = closest_point_on_segment({1, 2, 2}, a, a);
    CHECK(s.point == a);
    CHECK(s.distance_squared == Approx(9));
  }
  SECTION("NaN input is refused") {
    CHECK_THROWS_AS(closest_point_on_segment({NAN, 0, 0}, a, b), InvalidInput);
    CHECK_THROWS_AS(closest_point_on_segment({0, 0, 0}, a, {INFINITY, 0, 0}), InvalidInput);
  }
}

TEST_CASE("closest point on a triangle: every region", "[query][closest]") {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  struct Case {
    glm::dvec3 p, expected;
    TriangleRegion region;
  };
  const Case cases[] = {
      {{0.2, 0.2, 0.5}, {0.2, 0.2, 0}, TriangleRegion::Face},
      {{-1, -1, 0.3}, a, TriangleRegion::VertexA},
      {{2, -0.5, 0}, b, TriangleRegion::VertexB},
      {{-0.2, 3, 1}, c, TriangleRegion::VertexC},
      {{0.5, -1, 0}, {0.5, 0, 0}, TriangleRegion::EdgeAB},
      {{1, 1, -2}, {0.5, 0.5, 0}, TriangleRegion::EdgeBC},
      {{-1, 0.5, 0}, {0, 0.5, 0}, TriangleRegion::EdgeCA},
  };
  for (const Case& k : cases) {
    INFO("p = (" << k.p.x << ", " << k.p.y << ", " << k.p.z << ")");
    const TrianglePoint q = closest_point_on_triangle(k.p, a, b, c);
    CHECK(to_string(q.region) == std::string(to_string(k.region)));
    CHECK(glm::length(q.point - k.expected) < 1e-15);
    CHECK(glm::length(q.barycentric.x * a + q.barycentric.y * b + q.barycentric.z * c - q.point) <
          1e-15);
    CHECK(q.distance_squared ==
          Approx(glm::dot(k.p - k.expected, k.p - k.expected)).epsilon(1e-12));
  }
}

TEST_CASE("closest point on a triangle: points on its edges and corners", "[query][closest]") {
  std::mt19937_64 rng(11);
  INFO("seed 11");
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
    const glm::dvec3 corners[] = {a, b, c};
    const TriangleRegion corner_regions[] = {TriangleRegion::VertexA, TriangleRegion::VertexB,
                                             TriangleRegion::VertexC};
    for (int i = 0; i < 3; ++i) {
      const TrianglePoint q = closest_point_on_triangle(corners[i], a, b, c);
      CHECK(q.region == corner_regions[i]);
      CHECK(q.point == corners[i]);
      CHECK(q.distance_squared == 0);
    }
    const double t = uniform(rng, 0.05, 0.95);
    const glm::dvec3 on_ab = a + t * (b - a);
    const TrianglePoint q = closest_point_on_triangle(on_ab, a, b, c);
    CHECK(q.region == TriangleRegion::EdgeAB);
    CHECK(std::sqrt(q.distance_squared) < 1e-15 * (1 + glm::length(on_ab)) * 4);
  }
}

TEST_CASE("closest point on a triangle agrees with dense sampling", "[query][closest]") {
  const std::uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  INFO("seed " << seed);
  constexpr int kGrid = 120;
  for (int trial = 0; trial < 160; ++trial) {
    INFO("trial " << trial);
    const std::vector<glm::dvec3> t = random_triangle(rng, trial);
    const glm::dvec3 p = random_point(rng, 2);
    const TrianglePoint q = closest_point_on_triangle(p, t[0], t[1], t[2]);
    // Invariants: q is a convex combination of the corners, at the stated distance.
    CHECK(q.barycentric.x >= 0);
    CHECK(q.barycentric.y >= 0);
    CHECK(q.barycentric.z >= 0);
    CHECK(q.barycentric.x + q.barycentric.y + q.barycentric.z ==
          Approx(1).epsilon(0).margin(1e-12));
    const glm::dvec3 combined =
        q.barycentric.x * t[0] + q.barycentric.y * t[1] + q.barycentric.z * t[2];
    CHECK(glm::length(combined - q.point) < 1e-12);
    CHECK(q.distance_squared ==
          Approx(glm::dot(p - q.point, p - q.point)).epsilon(0).margin(1e-14));
    // Optimality (projection onto a convex set): no corner lies beyond q as seen from p.
    for (const glm::dvec3& corner : t) CHECK(glm::dot(p - q.point, corner - q.point) <= 1e-12);
    // The dense bound: true minimum <= grid minimum <= true minimum + longest side / n.
    const double longest =
        std::max({glm::length(t[1] - t[0]), glm::length(t[2] - t[1]), glm::length(t[0] - t[2])});
    const double dense = dense_distance(p, t[0], t[1], t[2], kGrid);
    const double found = std::sqrt(q.distance_squared);
    CHECK(found <= dense + 1e-12);
    CHECK(found >= dense - longest / kGrid - 1e-12);
  }
}

TEST_CASE("closest point on a triangle: bad input", "[query][closest]") {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK_THROWS_AS(closest_point_on_triangle({NAN, 0, 0}, a, b, c), InvalidInput);
  CHECK_THROWS_AS(closest_point_on_triangle({0, 0, 0}, a, b, {0, -INFINITY, 0}), InvalidInput);
  CHECK_THROWS_WITH(closest_point_on_triangle({0, NAN, 0}, a, b, c),
                    Catch::Contains("closest_point_on_triangle"));
}
