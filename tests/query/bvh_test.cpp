// Protects the triangle BVH (src/query/bvh.h): nearest-point and ray answers equal the
// naive loop over every triangle (same triangle, same point, bit for bit) on random
// queries per scene, degenerate triangles included; and its bad-input refusals.
#include <cmath>
#include <optional>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "mesh/errors.h"
#include "query_scenes.h"

using namespace dgp;
using namespace dgp::query;
using namespace dgp::test;

namespace {

// The answer by definition: every triangle, ties to the smaller index.
NearestHit naive_closest(const std::vector<Triangle>& triangles, const glm::dvec3& p) {
  NearestHit best;
  double best_d2 = INFINITY;
  for (Index i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    const TrianglePoint q = closest_point_on_triangle_unchecked(p, t.a, t.b, t.c);
    if (q.distance_squared < best_d2) {
      best_d2 = q.distance_squared;
      best = {q.point, std::sqrt(q.distance_squared), i, t.face, q.barycentric, q.region};
    }
  }
  return best;
}

std::optional<RayHit> naive_first_hit(const std::vector<Triangle>& triangles, const Ray& ray) {
  std::optional<RayHit> best;
  for (Index i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    const auto hit = intersect_ray_triangle(ray, t.a, t.b, t.c);
    if (hit && (!best || hit->t < best->t))
      best = RayHit{hit->t, ray.at(hit->t), i, t.face, hit->u, hit->v};
  }
  return best;
}

void bounds(const std::vector<Triangle>& triangles, glm::dvec3& lo, glm::dvec3& hi) {
  lo = hi = triangles.front().a;
  for (const Triangle& t : triangles)
    for (const glm::dvec3& p : {t.a, t.b, t.c}) lo = glm::min(lo, p), hi = glm::max(hi, p);
}

void check_nearest(const TriangleScene& scene, std::uint64_t seed) {
  INFO(scene.name << ", seed " << seed << ", " << kQueriesPerScene << " queries");
  const TriangleBvh bvh(scene.triangles);
  REQUIRE(bvh.size() == scene.triangles.size());
  glm::dvec3 lo, hi;
  bounds(scene.triangles, lo, hi);
  std::mt19937_64 rng(seed);
  int mismatches = 0;
  for (int k = 0; k < kQueriesPerScene; ++k) {
    const glm::dvec3 p = query_point(scene.triangles, lo, hi, rng);
    const NearestHit fast = bvh.closest_point(p), slow = naive_closest(scene.triangles, p);
    if (fast.triangle != slow.triangle || fast.point != slow.point ||
        fast.distance != slow.distance) {
      if (++mismatches <= 3) {
        INFO("query " << k << ": bvh triangle " << fast.triangle << " at " << fast.distance
                      << ", naive triangle " << slow.triangle << " at " << slow.distance);
        CHECK(false);
      }
    }
  }
  CHECK(mismatches == 0);
}

void check_rays(const TriangleScene& scene, std::uint64_t seed) {
  INFO(scene.name << ", seed " << seed << ", " << kQueriesPerScene << " rays");
  const TriangleBvh bvh(scene.triangles);
  glm::dvec3 lo, hi;
  bounds(scene.triangles, lo, hi);
  std::mt19937_64 rng(seed);
  int mismatches = 0, hits = 0;
  for (int k = 0; k < kQueriesPerScene; ++k) {
    Ray ray{query_point(scene.triangles, lo, hi, rng),
            query_point(scene.triangles, lo, hi, rng) - query_point(scene.triangles, lo, hi, rng)};
    if (glm::dot(ray.direction, ray.direction) == 0) continue;
    if (k % 4 == 0) ray.t_max = uniform01(rng);  // bounded rays too
    const auto fast = bvh.first_hit(ray), slow = naive_first_hit(scene.triangles, ray);
    hits += slow ? 1 : 0;
    const bool same = fast.has_value() == slow.has_value() &&
                      (!fast || (fast->t == slow->t && fast->triangle == slow->triangle));
    if (!same || bvh.any_hit(ray) != slow.has_value()) {
      if (++mismatches <= 3) {
        INFO("ray " << k << ": bvh " << (fast ? fast->t : -1.0) << ", naive "
                    << (slow ? slow->t : -1.0));
        CHECK(false);
      }
    }
  }
  CHECK(mismatches == 0);
  CHECK(hits > kQueriesPerScene / 20);  // the rays do reach the geometry
}

}  // namespace

// One test case per scene, so each stays within the time budget of a Debug build.
TEST_CASE("BVH nearest point equals the naive answer: icosphere", "[query][bvh]") {
  check_nearest(triangle_scenes()[0], 1);
}
TEST_CASE("BVH nearest point equals the naive answer: jittered torus", "[query][bvh]") {
  check_nearest(triangle_scenes()[1], 2);
}
TEST_CASE("BVH nearest point equals the naive answer: grid with degenerate triangles",
          "[query][bvh]") {
  check_nearest(triangle_scenes()[2], 3);
}
TEST_CASE("BVH nearest point equals the naive answer: nefertiti", "[query][bvh]") {
  check_nearest(triangle_scenes()[3], 4);
}

TEST_CASE("BVH ray queries equal the naive answer: icosphere", "[query][bvh][ray]") {
  check_rays(triangle_scenes()[0], 10);
}
TEST_CASE("BVH ray queries equal the naive answer: jittered torus", "[query][bvh][ray]") {
  check_rays(triangle_scenes()[1], 11);
}
TEST_CASE("BVH ray queries equal the naive answer: grid with degenerate triangles",
          "[query][bvh][ray]") {
  check_rays(triangle_scenes()[2], 12);
}
TEST_CASE("BVH ray queries equal the naive answer: nefertiti", "[query][bvh][ray]") {
  check_rays(triangle_scenes()[3], 13);
}

TEST_CASE("BVH keeps faces and handles tiny inputs", "[query][bvh]") {
  SECTION("a single triangle") {
    const TriangleBvh bvh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 7}});
    const NearestHit q = bvh.closest_point({0.25, 0.25, 3});
    CHECK(q.face == 7);
    CHECK(q.triangle == 0);
    CHECK(q.distance == 3);
    CHECK(q.region == TriangleRegion::Face);
  }
  SECTION("polygon faces are fanned, each triangle tagged with its face") {
    const Mesh cube_mesh = cube();
    const std::vector<Triangle> triangles = mesh_triangles(cube_mesh);
    REQUIRE(triangles.size() == 12);
    for (std::size_t i = 0; i < triangles.size(); ++i) CHECK(triangles[i].face == i / 2);
  }
}

TEST_CASE("BVH refuses bad input", "[query][bvh]") {
  const TriangleBvh empty;
  CHECK_THROWS_AS(empty.closest_point({0, 0, 0}), InvalidInput);
  CHECK_FALSE(empty.first_hit({{0, 0, 0}, {1, 0, 0}}).has_value());
  CHECK_THROWS_AS(TriangleBvh({{{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}, 0}}), InvalidInput);
  const TriangleBvh bvh(mesh_triangles(icosphere(1)));
  CHECK_THROWS_AS(bvh.closest_point({0, INFINITY, 0}), InvalidInput);
  CHECK_THROWS_AS(bvh.first_hit({{0, 0, 0}, {0, 0, 0}}), InvalidInput);
  CHECK_THROWS_AS(bvh.any_hit({{NAN, 0, 0}, {1, 0, 0}}), InvalidInput);
  Ray backwards{{0, 0, 0}, {1, 0, 0}};
  backwards.t_min = 2, backwards.t_max = 1;
  CHECK_THROWS_AS(bvh.first_hit(backwards), InvalidInput);
}
