// Protects A6 §7 (extra credit, contracts in src/assignment/queries.h) on the track this test
// is built for: triangles_intersect on the degenerate configurations by hand and on lattice
// triangles, self_intersections_naive and _bvh against the framework's exact answers, and
// bad input. On the student stubs every case fails with NotImplemented, never a crash.
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "../track_fixture.h"
#include "assignment/track.h"
#include "mesh/errors.h"
#include "mesh/primitives.h"
#include "query/self_intersection.h"
#include "query/triangle_intersection.h"

using namespace dgp;
using glm::dvec3;

namespace {

const Track& a6x() { return dgp::test::track_under_test(); }

using Tri = std::array<dvec3, 3>;

bool meet(const Tri& p, const Tri& q) {
  return a6x().triangles_intersect(p[0], p[1], p[2], q[0], q[1], q[2]);
}

std::vector<std::pair<Index, Index>> as_pairs(const std::vector<FacePair>& pairs) {
  std::vector<std::pair<Index, Index>> out;
  for (const FacePair& p : pairs) out.emplace_back(p.a, p.b);
  return out;
}

std::vector<std::pair<Index, Index>> framework_pairs(const Mesh& mesh) {
  std::vector<std::pair<Index, Index>> out;
  for (const query::FacePair& p : query::self_intersections(mesh)) out.emplace_back(p.a, p.b);
  return out;
}

// Vertex `v` of the sphere moved through the middle to the far side.
Mesh pushed(Mesh mesh, Index v) {
  mesh.vertex(v).set_position(-1.3 * mesh.vertex(v).position());
  return mesh;
}

}  // namespace

TEST_CASE("A6x triangles_intersect: the degenerate configurations", "[A6][intersect]") {
  const Tri t{dvec3(0, 0, 0), dvec3(4, 0, 0), dvec3(0, 4, 0)};
  // Apart, in a parallel plane, piercing.
  CHECK_FALSE(meet(t, {dvec3(5, 5, 0), dvec3(6, 5, 0), dvec3(5, 6, 0)}));
  CHECK_FALSE(meet(t, {dvec3(0, 0, 1), dvec3(4, 0, 1), dvec3(0, 4, 1)}));
  CHECK(meet(t, {dvec3(1, 1, -1), dvec3(1, 1, 1), dvec3(2, 1, 0)}));
  // Touching at one point: a corner on the face, on a side, on a corner; and just above.
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(1, 1, 2), dvec3(2, 1, 2)}));
  CHECK(meet(t, {dvec3(2, 0, 0), dvec3(2, -1, 2), dvec3(2, 1, 2)}));
  CHECK(meet(t, {dvec3(4, 0, 0), dvec3(5, 0, 1), dvec3(5, 1, 1)}));
  CHECK_FALSE(meet(t, {dvec3(1, 1, 0x1p-30), dvec3(1, 1, 2), dvec3(2, 1, 2)}));
  // Sides crossing at one point; a side lying in the face.
  CHECK(meet(t, {dvec3(1, -1, 0), dvec3(1, 1, 0), dvec3(1, 0, 3)}));
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(2, 1, 0), dvec3(1, 1, 3)}));
  // Coplanar: overlapping, inside, apart, touching along a side, at a corner.
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(6, 1, 0), dvec3(1, 6, 0)}));
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(2, 1, 0), dvec3(1, 2, 0)}));
  CHECK_FALSE(meet(t, {dvec3(3, 3, 0), dvec3(6, 3, 0), dvec3(3, 6, 0)}));
  CHECK(meet(t, {dvec3(0, 0, 0), dvec3(4, 0, 0), dvec3(2, -3, 0)}));
  CHECK(meet(t, {dvec3(4, 0, 0), dvec3(6, 0, 0), dvec3(6, 2, 0)}));
  // Zero-area triangles: a segment piercing, a segment in the face, a point on and off it,
  // two segments on one line, apart.
  CHECK(meet(t, {dvec3(1, 1, -1), dvec3(1, 1, 1), dvec3(1, 1, 0)}));
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(2, 1, 0), dvec3(2, 1, 0)}));
  CHECK(meet(t, {dvec3(1, 1, 0), dvec3(1, 1, 0), dvec3(1, 1, 0)}));
  CHECK_FALSE(meet(t, {dvec3(1, 1, 1), dvec3(1, 1, 1), dvec3(1, 1, 1)}));
  const Tri segment{dvec3(0, 0, 5), dvec3(2, 0, 5), dvec3(1, 0, 5)};
  CHECK(meet(segment, {dvec3(2, 0, 5), dvec3(3, 0, 5), dvec3(3, 0, 5)}));
  CHECK_FALSE(meet(segment, {dvec3(3, 0, 5), dvec3(4, 0, 5), dvec3(4, 0, 5)}));
  // A sliver pierced through its inside, touching none of its sides.
  const Tri sliver{dvec3(0, 0, 0), dvec3(8, 0, 0), dvec3(4, 1e-6, 0)};
  CHECK(meet(sliver, {dvec3(4, 5e-7, 1), dvec3(3.99, 5e-7, -1), dvec3(4.01, 5e-7, -1)}));
}

TEST_CASE("A6x triangles_intersect: lattice triangles agree with the framework",
          "[A6][intersect]") {
  const std::uint64_t seed = 14;
  std::mt19937_64 rng(seed);
  auto lattice = [&] { return dvec3(double(rng() % 3), double(rng() % 3), double(rng() % 3)); };
  for (int k = 0; k < 2000; ++k) {
    const Tri p{lattice(), lattice(), lattice()}, q{lattice(), lattice(), lattice()};
    INFO("seed " << seed << ", pair #" << k);
    REQUIRE(meet(p, q) == query::triangles_intersect(p[0], p[1], p[2], q[0], q[1], q[2]));
  }
}

TEST_CASE("A6x self_intersections_naive and _bvh: the framework's pairs", "[A6][intersect]") {
  SECTION("a closed sphere has none") {
    const Mesh sphere = icosphere(2);
    CHECK(a6x().self_intersections_naive(sphere).empty());
    CHECK(a6x().self_intersections_bvh(sphere, a6x().build_bvh(sphere)).empty());
  }
  SECTION("one vertex pushed through: its faces against the far side") {
    const Mesh mesh = pushed(icosphere(2), 7);
    const auto want = framework_pairs(mesh);
    REQUIRE_FALSE(want.empty());
    CHECK(as_pairs(a6x().self_intersections_naive(mesh)) == want);
    CHECK(as_pairs(a6x().self_intersections_bvh(mesh, a6x().build_bvh(mesh))) == want);
  }
}

TEST_CASE("A6x bad input is refused with InvalidInput", "[A6][intersect][errors]") {
  const dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), nan(NAN, 0, 0);
  CHECK_THROWS_AS(a6x().triangles_intersect(a, b, c, nan, b, c), InvalidInput);
  CHECK_THROWS_AS(a6x().self_intersections_naive(Mesh()), InvalidInput);
  CHECK_THROWS_AS(a6x().self_intersections_naive(cube()), InvalidInput);  // quads
  Mesh sphere = icosphere(1);
  const Bvh bvh = a6x().build_bvh(sphere);
  sphere.vertex(0).set_position(nan);
  CHECK_THROWS_AS(a6x().self_intersections_naive(sphere), InvalidInput);
  CHECK_THROWS_AS(a6x().self_intersections_bvh(sphere, bvh), InvalidInput);
  CHECK_THROWS_AS(a6x().self_intersections_bvh(icosphere(1), Bvh{}), InvalidInput);
}
