// Protects assignment A6 (contracts in src/assignment/queries.h) on the track this test is
// built for: closest points on triangles (degenerate ones, points on edges and corners
// included) and meshes, the BVH's structure, its answers and its speed-up, ray hits, and
// bad input. The framework's own queries (src/query) are the second opinion. On the student
// stubs every case fails with NotImplemented, never a crash.
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "../track_fixture.h"
#include "assignment/track.h"
#include "mesh/errors.h"
#include "query_scenes.h"

using namespace dgp;
using namespace dgp::test;

namespace {

const Track& a6() { return dgp::test::track_under_test(); }

#if defined(NDEBUG) && !defined(DGP_CHECKED)  // the release preset
constexpr int kMeshQueries = 5000;
#else
constexpr int kMeshQueries = 300;
#endif

glm::dvec3 random_point(std::mt19937_64& rng, double extent) {
  return extent *
         glm::dvec3(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
}

// A random triangle; kinds 1-3 are degenerate (collinear, repeated corner, one point).
std::array<glm::dvec3, 3> random_triangle(std::mt19937_64& rng, int kind) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1);
  switch (kind % 5) {
    case 1: return {a, b, a + (3 * uniform01(rng) - 1) * (b - a)};
    case 2: return {a, b, b};
    case 3: return {a, a, a};
    default: return {a, b, random_point(rng, 1)};
  }
}

// Query points: random, a corner, or a point on a side of the triangle.
glm::dvec3 query_near(const std::array<glm::dvec3, 3>& t, std::mt19937_64& rng, int kind) {
  switch (kind % 4) {
    case 1: return t[rng() % 3];
    case 2: {
      const int i = int(rng() % 3);
      return t[i] + uniform01(rng) * (t[(i + 1) % 3] - t[i]);
    }
    default: return random_point(rng, 2);
  }
}

std::array<glm::dvec3, 3> corners(const Mesh& mesh, Index f) {
  const Halfedge h = mesh.face(f).halfedge();
  return {h.vertex().position(), h.tip().position(), h.next().tip().position()};
}

// Every problem of `bvh` as a BVH of `mesh` (empty: a valid BVH in the sense of §4).
std::vector<std::string> bvh_problems(const Mesh& mesh, const Bvh& bvh);

}  // namespace

TEST_CASE("A6 closest_point_on_triangle: random and degenerate triangles", "[A6][triangle]") {
  const std::uint64_t seed = 61;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 2000; ++k) {
    const std::array<glm::dvec3, 3> t = random_triangle(rng, k);
    const glm::dvec3 p = query_near(t, rng, k / 5);
    INFO("case " << k);
    const ClosestPoint got = a6().closest_point_on_triangle(p, t[0], t[1], t[2]);
    const query::TrianglePoint want = query::closest_point_on_triangle(p, t[0], t[1], t[2]);
    CHECK(got.face == kNoIndex);
    CHECK(got.distance == Approx(std::sqrt(want.distance_squared)).epsilon(0).margin(1e-12));
    CHECK(got.distance == Approx(glm::length(p - got.point)).epsilon(0).margin(1e-12));
    // The point lies on the triangle.
    CHECK(query::distance_squared_to_triangle(got.point, t[0], t[1], t[2]) < 1e-24);
  }
}

TEST_CASE("A6 closest_point_on_mesh: every face tried", "[A6][mesh]") {
  const std::uint64_t seed = 62;
  std::mt19937_64 rng(seed);
  for (const char* name : {"icosphere(2)", "nefertiti"}) {
    const Mesh mesh = std::string(name) == "nefertiti" ? scene_mesh("nefertiti.off") : icosphere(2);
    const query::TriangleBvh oracle = query::TriangleBvh::from_mesh(mesh);
    for (int k = 0; k < 200; ++k) {
      const glm::dvec3 p = random_point(rng, 1.5);
      INFO(name << ", seed " << seed << ", query " << k);
      const ClosestPoint got = a6().closest_point_on_mesh(mesh, p);
      CHECK(got.distance == Approx(oracle.closest_point(p).distance).epsilon(0).margin(1e-12));
      REQUIRE(got.face < mesh.face_slots());
      const auto [a, b, c] = corners(mesh, got.face);
      CHECK(query::distance_squared_to_triangle(got.point, a, b, c) < 1e-24);
    }
  }
}

TEST_CASE("A6 build_bvh: structure", "[A6][bvh]") {
  for (NamedMesh& m : closed_triangle_meshes()) {
    INFO(m.name);
    const std::vector<std::string> problems = bvh_problems(m.mesh, a6().build_bvh(m.mesh));
    for (const std::string& problem : problems) FAIL_CHECK(problem);
    CHECK(problems.empty());
  }
  const Mesh nefertiti = scene_mesh("nefertiti.off");
  CHECK(bvh_problems(nefertiti, a6().build_bvh(nefertiti)).empty());
}

TEST_CASE("A6 closest_point_bvh: same answers as closest_point_on_mesh", "[A6][bvh]") {
  const std::uint64_t seed = 64;
  std::mt19937_64 rng(seed);
  for (const char* name : {"icosphere(3)", "torus jittered", "nefertiti"}) {
    const std::string n(name);
    const Mesh mesh = n == "nefertiti"      ? scene_mesh("nefertiti.off")
                      : n == "icosphere(3)" ? icosphere(3)
                                            : jittered(fan_triangulated(torus(16, 8)), 0.3, 4);
    const Bvh bvh = a6().build_bvh(mesh);
    const BoundingBox box = bounding_box(mesh);
    for (int k = 0; k < kMeshQueries; ++k) {
      const glm::dvec3 p =
          box.min - 0.5 * (box.max - box.min) +
          2.0 * (box.max - box.min) * glm::dvec3(uniform01(rng), uniform01(rng), uniform01(rng));
      INFO(name << ", seed " << seed << ", query " << k);
      const ClosestPoint fast = a6().closest_point_bvh(mesh, bvh, p);
      const ClosestPoint slow = a6().closest_point_on_mesh(mesh, p);
      CHECK(fast.distance == Approx(slow.distance).epsilon(0).margin(1e-12 * box.diagonal()));
    }
  }
}

TEST_CASE("A6 closest_point_bvh beats the naive loop on a large mesh", "[A6][bvh][timing]") {
  // The ratio of two times measured in this run, not an absolute time: icosphere(5) has
  // 20480 faces, and a pruned walk visits a few dozen of them per query.
  const Mesh mesh = icosphere(5);
  const Bvh bvh = a6().build_bvh(mesh);
  std::mt19937_64 rng(65);
  std::vector<glm::dvec3> points;
  for (int k = 0; k < 8; ++k) points.push_back(random_point(rng, 1.5));
  using Clock = std::chrono::steady_clock;
  double checksum = 0;
  const auto t0 = Clock::now();
  for (const glm::dvec3& p : points) checksum += a6().closest_point_on_mesh(mesh, p).distance;
  const auto t1 = Clock::now();
  for (int repeat = 0; repeat < 10; ++repeat)
    for (const glm::dvec3& p : points)
      checksum -= a6().closest_point_bvh(mesh, bvh, p).distance / 10;
  const auto t2 = Clock::now();
  const double naive = std::chrono::duration<double>(t1 - t0).count();
  const double fast = std::chrono::duration<double>(t2 - t1).count() / 10;
  INFO("naive " << naive << " s, bvh " << fast << " s per 8 queries");
  CHECK(std::abs(checksum) < 1e-9);
  CHECK(naive > 20 * fast);
}

TEST_CASE("A6 ray_triangle_intersect: hits and misses on random and degenerate triangles",
          "[A6][ray]") {
  const std::uint64_t seed = 66;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::array<glm::dvec3, 3> t = random_triangle(rng, k);
    const glm::dvec3 origin = random_point(rng, 2);
    const glm::dvec3 target = (t[0] + t[1] + t[2]) / 3.0 + random_point(rng, 0.5);
    const glm::dvec3 direction = target - origin;
    const query::Ray ray{origin, direction};
    const auto want = query::intersect_ray_triangle(ray, t[0], t[1], t[2]);
    if (want && want->is_near_edge) continue;  // either answer is right within a hair
    INFO("case " << k);
    const auto got = a6().ray_triangle_intersect(origin, direction, t[0], t[1], t[2]);
    REQUIRE(got.has_value() == want.has_value());
    if (!got) continue;
    ++hits;
    CHECK(got->t == Approx(want->t).epsilon(1e-9));
    CHECK(got->u == Approx(want->u).epsilon(0).margin(1e-9));
    CHECK(got->v == Approx(want->v).epsilon(0).margin(1e-9));
  }
  CHECK(hits > 300);
  // A ray in the plane of the triangle, and one pointing away.
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK_FALSE(a6().ray_triangle_intersect({-1, 0.2, 0}, {1, 0, 0}, a, b, c).has_value());
  CHECK_FALSE(a6().ray_triangle_intersect({0.2, 0.2, 1}, {0, 0, 1}, a, b, c).has_value());
  const auto down = a6().ray_triangle_intersect({0.2, 0.3, 2}, {0, 0, -4}, a, b, c);
  REQUIRE(down.has_value());
  CHECK(down->t == Approx(0.5));
  CHECK(down->u == Approx(0.2));
  CHECK(down->v == Approx(0.3));
}

TEST_CASE("A6 bad input is refused with InvalidInput", "[A6][errors]") {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), nan(NAN, 0, 0);
  CHECK_THROWS_AS(a6().closest_point_on_triangle(nan, a, b, c), InvalidInput);
  CHECK_THROWS_AS(a6().closest_point_on_triangle(a, a, b, {0, INFINITY, 0}), InvalidInput);
  const Mesh sphere = icosphere(1);
  CHECK_THROWS_AS(a6().closest_point_on_mesh(sphere, nan), InvalidInput);
  CHECK_THROWS_AS(a6().closest_point_on_mesh(Mesh(), a), InvalidInput);
  CHECK_THROWS_AS(a6().closest_point_on_mesh(cube(), a), InvalidInput);  // quads
  CHECK_THROWS_AS(a6().build_bvh(cube()), InvalidInput);
  CHECK_THROWS_AS(a6().build_bvh(Mesh()), InvalidInput);
  CHECK_THROWS_AS(a6().closest_point_bvh(sphere, a6().build_bvh(sphere), nan), InvalidInput);
  CHECK_THROWS_AS(a6().ray_triangle_intersect(a, {0, 0, 0}, a, b, c), InvalidInput);
  CHECK_THROWS_AS(a6().ray_triangle_intersect(nan, {0, 0, 1}, a, b, c), InvalidInput);
}

namespace {

// Walks the nodes from the root, checking indices, box containment and leaf sizes, then
// that each face appears exactly once.
std::vector<std::string> bvh_problems(const Mesh& mesh, const Bvh& bvh) {
  std::vector<std::string> problems;
  if (bvh.nodes.empty()) return {"no nodes"};
  if (bvh.faces.size() != mesh.n_faces())
    problems.push_back("faces lists " + std::to_string(bvh.faces.size()) + " entries for " +
                       std::to_string(mesh.n_faces()) + " faces");
  auto contains = [](const BvhNode& n, const glm::dvec3& p) {
    return glm::all(glm::lessThanEqual(n.box_min, p)) && glm::all(glm::lessThanEqual(p, n.box_max));
  };
  std::vector<int> seen(mesh.face_slots(), 0);
  std::vector<Index> stack{0};
  std::size_t visited = 0;
  while (!stack.empty() && problems.size() < 10) {
    const Index i = stack.back();
    stack.pop_back();
    if (i >= bvh.nodes.size() || ++visited > bvh.nodes.size()) {
      problems.push_back("node " + std::to_string(i) + " out of range or reached twice");
      break;
    }
    const BvhNode& n = bvh.nodes[i];
    if (n.count == 0) {
      for (Index child : {n.left, n.right}) {
        if (child >= bvh.nodes.size()) {
          problems.push_back("node " + std::to_string(i) + ": bad child");
          continue;
        }
        const BvhNode& c = bvh.nodes[child];
        if (!contains(n, c.box_min) || !contains(n, c.box_max))
          problems.push_back("node " + std::to_string(child) + "'s box is not inside its parent's");
        stack.push_back(child);
      }
      continue;
    }
    if (n.count > 8)
      problems.push_back("leaf " + std::to_string(i) + " holds " + std::to_string(n.count) +
                         " faces (at most 8)");
    if (std::size_t(n.first) + n.count > bvh.faces.size()) {
      problems.push_back("leaf " + std::to_string(i) + " out of range");
      continue;
    }
    for (Index k = n.first; k < n.first + n.count; ++k) {
      const Index f = bvh.faces[k];
      if (f >= mesh.face_slots()) {
        problems.push_back("face index out of range");
        continue;
      }
      ++seen[f];
      for (const glm::dvec3& p : corners(mesh, f))
        if (!contains(n, p))
          problems.push_back("leaf " + std::to_string(i) + "'s box misses a corner of f" +
                             std::to_string(f));
    }
  }
  for (Face f : mesh.faces())
    if (seen[f.index()] != 1)
      problems.push_back(to_string(f) + " appears " + std::to_string(seen[f.index()]) +
                         " times in the leaves");
  return problems;
}

}  // namespace
