// Protects inside/outside (src/query/inside.h): ray parity with its winding-number
// fallback agrees with the winding number itself and with shapes whose inside is known,
// points on the surface count as inside, and open meshes are refused.
#include "query/inside.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "mesh/errors.h"
#include "mesh/geometry.h"
#include "query_scenes.h"

using namespace dgp;
using namespace dgp::query;
using namespace dgp::test;

TEST_CASE("inside a sphere and a torus as their equations say", "[query][inside]") {
  const std::uint64_t seed = 21;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  const InsideTest sphere(icosphere(3));
  const InsideTest ring(fan_triangulated(torus(32, 16, 1.0, 0.35)));
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec3 p(3 * uniform01(rng) - 1.5, 3 * uniform01(rng) - 1.5,
                       3 * uniform01(rng) - 1.5);
    const double r = glm::length(p);
    // The icosphere's faces lie between radius 0.99 and 1 (its vertices are on the sphere).
    if (r < 0.98 || r > 1.0) CHECK(sphere.contains(p) == (r < 0.98));
    const double tube = std::hypot(std::hypot(p.x, p.y) - 1.0, p.z);
    if (tube < 0.33 || tube > 0.351) CHECK(ring.contains(p) == (tube < 0.33));
  }
}

TEST_CASE("inside agrees with the winding number on a real model", "[query][inside]") {
  const std::uint64_t seed = 22;
  INFO("seed " << seed << ", scenes/cow.off");
  const Mesh cow = scene_mesh("cow.off");
  const InsideTest inside(cow);
  const std::vector<Triangle> triangles = mesh_triangles(cow);
  std::mt19937_64 rng(seed);
  const glm::dvec3 lo(-0.6, -0.6, -0.6), size(1.2, 1.2, 1.2);
  int inside_count = 0;
  for (int k = 0; k < 300; ++k) {
    const glm::dvec3 p = lo + size * glm::dvec3(uniform01(rng), uniform01(rng), uniform01(rng));
    const double w = winding_number(triangles, p);
    INFO("p = (" << p.x << ", " << p.y << ", " << p.z << "), winding " << w);
    // Closed mesh: the winding number is an integer away from the surface.
    CHECK(std::abs(w - std::round(w)) < 1e-6);
    CHECK(inside.contains(p) == (w > 0.5));
    inside_count += w > 0.5;
  }
  CHECK(inside_count > 0);  // the box does reach into the cow
}

TEST_CASE("inside: points on the surface and on rays lined up with corners", "[query][inside]") {
  const Mesh octahedron = fan_triangulated(icosphere(0));
  const Mesh box = fan_triangulated(cube());
  const InsideTest sphere(octahedron), cube_test(box);
  SECTION("vertices and edge midpoints count as inside") {
    for (Vertex v : octahedron.vertices()) CHECK(sphere.contains(v.position()));
    for (Edge e : box.edges())
      CHECK(cube_test.contains(0.5 * (e.v0().position() + e.v1().position())));
  }
  SECTION("points lined up with the cube's corners and edges") {
    const glm::dvec3 lo = bounding_box(box).min, hi = bounding_box(box).max;
    const glm::dvec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j) {
        const glm::dvec3 p = centre + glm::dvec3(i * half.x / 2, j * half.y / 2, 0.0);
        const bool expected = std::abs(i) <= 2 && std::abs(j) <= 2;  // |coordinate| <= half
        INFO("i " << i << ", j " << j);
        CHECK(cube_test.contains(p) == expected);
      }
  }
}

TEST_CASE("inside refuses open meshes and NaN", "[query][inside]") {
  CHECK_THROWS_AS(InsideTest(grid(2, 2)), InvalidInput);
  CHECK_THROWS_AS(InsideTest(Mesh()), InvalidInput);
  const InsideTest inside(icosphere(1));
  CHECK_THROWS_AS(inside.contains({NAN, 0, 0}), InvalidInput);
  CHECK_THROWS_AS(winding_number({}, {0, INFINITY, 0}), InvalidInput);
}
