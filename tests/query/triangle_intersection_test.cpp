// Protects the exact triangle-triangle test (src/query/triangle_intersection.h): every
// degenerate configuration by hand, and agreement with an independent definition (two closed
// triangles meet exactly when a side of one meets the other) on random triangles whose
// corners sit on a coarse grid, where touching and coplanar cases are the rule.
//
// The degenerate configurations (handout A6 §7 lists the same ones):
//   - disjoint: apart, and in parallel planes;
//   - crossing: one pierces the other; edge-edge crossing at one point;
//   - vertex on face, vertex on edge, vertex on vertex (touching at one point);
//   - an edge lying in the other's face;
//   - coplanar: overlapping, one inside the other, disjoint, touching along an edge,
//     touching at a vertex;
//   - sharing a vertex only; sharing an edge (hinged), and folded flat onto each other;
//   - near misses: a corner one ulp above or below the face;
//   - slivers: a corner 1e-17 off the opposite side;
//   - zero-area triangles (the union of their sides): a segment piercing, a segment lying
//     on a face, a point on a face and off it, two segments on one line.
#include "query/triangle_intersection.h"

#include <array>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

using namespace dgp::query;
using glm::dvec3;

namespace {

using Tri = std::array<dvec3, 3>;

// The answer in every order of both triangles' corners and of the two triangles.
bool meet_in_every_order(const Tri& p, const Tri& q) {
  const bool first = triangles_intersect(p[0], p[1], p[2], q[0], q[1], q[2]);
  static constexpr int kOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                        {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& o : kOrders)
    for (const auto& r : kOrders) {
      const bool pq = triangles_intersect(p[o[0]], p[o[1]], p[o[2]], q[r[0]], q[r[1]], q[r[2]]);
      const bool qp = triangles_intersect(q[r[0]], q[r[1]], q[r[2]], p[o[0]], p[o[1]], p[o[2]]);
      if (pq != first || qp != first) FAIL("the answer depends on the corners' order");
    }
  return first;
}

// Two closed triangles meet exactly when a side of one meets the other triangle.
bool meet_by_sides(const Tri& p, const Tri& q) {
  for (int i = 0; i < 3; ++i) {
    if (segment_intersects_triangle(p[i], p[(i + 1) % 3], q[0], q[1], q[2])) return true;
    if (segment_intersects_triangle(q[i], q[(i + 1) % 3], p[0], p[1], p[2])) return true;
  }
  return false;
}

const Tri kBase{dvec3{0, 0, 0}, dvec3{4, 0, 0}, dvec3{0, 4, 0}};

}  // namespace

TEST_CASE("triangles_intersect: disjoint and crossing", "[triangle_intersection]") {
  SECTION("apart") {
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{5, 5, 1}, {6, 5, 1}, {5, 6, 2}}));
  }
  SECTION("parallel planes") {
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{0, 0, 1}, {4, 0, 1}, {0, 4, 1}}));
  }
  SECTION("one pierces the other") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, -1}, {1, 1, 1}, {2, 2, 1}}));
  }
  SECTION("edge-edge crossing at one point") {
    CHECK(meet_in_every_order(kBase, {dvec3{2, -1, 1}, {2, 1, -1}, {2, -3, -3}}));
  }
  SECTION("the planes cross but the triangles pass by") {
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{3, 3, -1}, {3, 3, 1}, {5, 5, 0}}));
  }
}

TEST_CASE("triangles_intersect: touching at a point or along a segment",
          "[triangle_intersection]") {
  SECTION("vertex on face") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, 0}, {1, 1, 2}, {2, 1, 2}}));
  }
  SECTION("vertex on edge") {
    CHECK(meet_in_every_order(kBase, {dvec3{2, 0, 0}, {2, -1, 2}, {3, -1, 2}}));
  }
  SECTION("vertex on vertex") {
    CHECK(meet_in_every_order(kBase, {dvec3{4, 0, 0}, {5, 0, 1}, {5, 1, 1}}));
  }
  SECTION("shared vertex only, hinged away") {
    CHECK(meet_in_every_order(kBase, {dvec3{0, 0, 0}, {-1, -1, 1}, {-2, 0, 1}}));
  }
  SECTION("edge lying in the other's face") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, 0}, {2, 1, 0}, {1, 1, 3}}));
  }
  SECTION("shared edge, hinged") {
    CHECK(meet_in_every_order(kBase, {dvec3{4, 0, 0}, {0, 4, 0}, {3, 3, 2}}));
  }
  SECTION("a corner one ulp above or below the face") {
    const double above = std::nextafter(0.0, 1.0), below = std::nextafter(0.0, -1.0);
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{1, 1, above}, {1, 1, 2}, {2, 1, 2}}));
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, below}, {1, 1, 2}, {2, 1, 2}}));
  }
}

TEST_CASE("triangles_intersect: coplanar triangles", "[triangle_intersection]") {
  SECTION("overlapping") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, 0}, {5, 1, 0}, {1, 5, 0}}));
  }
  SECTION("one inside the other") {
    CHECK(meet_in_every_order(kBase, {dvec3{0.5, 0.5, 0}, {1, 0.5, 0}, {0.5, 1, 0}}));
  }
  SECTION("disjoint") {
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{3, 3, 0}, {5, 3, 0}, {3, 5, 0}}));
  }
  SECTION("touching along an edge, opposite sides") {
    CHECK(meet_in_every_order(kBase, {dvec3{4, 0, 0}, {0, 4, 0}, {4, 4, 0}}));
  }
  SECTION("folded flat onto each other (shared edge, same side)") {
    CHECK(meet_in_every_order(kBase, {dvec3{4, 0, 0}, {0, 4, 0}, {1, 1, 0}}));
  }
  SECTION("touching at a vertex") {
    CHECK(meet_in_every_order(kBase, {dvec3{4, 0, 0}, {6, 0, 0}, {5, -2, 0}}));
  }
  SECTION("a vertex one ulp short of the other's edge") {
    const double short_of = std::nextafter(2.0, 3.0);
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{short_of, 2, 0}, {5, 3, 0}, {3, 5, 0}}));
    CHECK(meet_in_every_order(kBase, {dvec3{2, 2, 0}, {5, 3, 0}, {3, 5, 0}}));
  }
  SECTION("in a tilted plane, where the projection is not axis-aligned") {
    const Tri p{dvec3{0, 0, 0}, {1, 1, 1}, {1, 0, 3}};
    const Tri inside{dvec3{0.5, 0.5, 0.5}, dvec3{1, 0.5, 2}, dvec3{0.75, 0.25, 1.25}};
    CHECK(meet_in_every_order(p, {p[1], p[2], dvec3{2, 1, 4}}));  // shared edge, coplanar
    CHECK(meet_in_every_order(p, inside));
  }
}

TEST_CASE("triangles_intersect: slivers and zero-area triangles", "[triangle_intersection]") {
  SECTION("sliver: a corner 1e-17 off the opposite side") {
    const Tri sliver{dvec3{0, 0, 1}, {4, 0, 1}, {2, 1e-17, 1}};
    CHECK_FALSE(meet_in_every_order(kBase, sliver));
    CHECK(meet_in_every_order({dvec3{2, -1, 1}, {2, 1, 1}, {2, 0, 0}}, sliver));
  }
  SECTION("a segment (collinear corners) piercing a face") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, -1}, {1, 1, 0.5}, {1, 1, 1}}));
  }
  SECTION("a segment lying on a face, and one above it") {
    CHECK(meet_in_every_order(kBase, {dvec3{1, 1, 0}, {2, 1, 0}, {3, 1, 0}}));
    CHECK_FALSE(meet_in_every_order(kBase, {dvec3{1, 1, 1}, {2, 1, 1}, {3, 1, 1}}));
  }
  SECTION("a point (all corners equal) on a face, on an edge, and off it") {
    const dvec3 on{1, 2, 0}, edge{2, 2, 0}, off{2.5, 2.5, 0};
    CHECK(meet_in_every_order(kBase, {on, on, on}));
    CHECK(meet_in_every_order(kBase, {edge, edge, edge}));
    CHECK_FALSE(meet_in_every_order(kBase, {off, off, off}));
  }
  SECTION("two segments on one line: overlapping, touching, apart") {
    const Tri s{dvec3{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    CHECK(meet_in_every_order(s, {dvec3{1.5, 1.5, 1.5}, {3, 3, 3}, {4, 4, 4}}));
    CHECK(meet_in_every_order(s, {dvec3{2, 2, 2}, {3, 3, 3}, {4, 4, 4}}));
    CHECK_FALSE(meet_in_every_order(s, {dvec3{2.5, 2.5, 2.5}, {3, 3, 3}, {4, 4, 4}}));
  }
  SECTION("skew segments pass by; crossing segments meet") {
    const Tri s{dvec3{0, 0, 0}, {2, 0, 0}, {1, 0, 0}};
    CHECK_FALSE(meet_in_every_order(s, {dvec3{1, -1, 1}, {1, 1, 1}, {1, 0, 1}}));
    CHECK(meet_in_every_order(s, {dvec3{1, -1, 0}, {1, 1, 0}, {1, 0, 0}}));
  }
}

TEST_CASE("triangles_intersect: equals the side-by-side definition on grid triangles",
          "[triangle_intersection]") {
  const std::uint64_t seed = GENERATE(11u, 12u, 13u, 14u);
  const int grid = GENERATE(2, 4, 16);
  std::mt19937_64 rng(seed);
  INFO("seed " << seed << " grid " << grid);
  auto corner = [&] {
    return dvec3(double(rng() % (grid + 1)), double(rng() % (grid + 1)),
                 double(rng() % (grid + 1)));
  };
  int meeting = 0, coplanar_or_degenerate = 0;
  for (int k = 0; k < 4000; ++k) {
    Tri p{corner(), corner(), corner()};
    Tri q{corner(), corner(), corner()};
    if (k % 4 == 1) q[2].z = p[0].z, q[1].z = p[0].z, q[0].z = p[0].z, p[1].z = p[2].z = p[0].z;
    if (k % 4 == 2) q[0] = p[0];  // a shared corner
    INFO("case " << k);
    const bool answer = triangles_intersect(p[0], p[1], p[2], q[0], q[1], q[2]);
    REQUIRE(answer == meet_by_sides(p, q));
    REQUIRE(answer == triangles_intersect(q[2], q[0], q[1], p[1], p[0], p[2]));
    meeting += answer;
    coplanar_or_degenerate += is_collinear(p[0], p[1], p[2]) || k % 4 == 1;
  }
  CHECK(meeting > 400);  // both answers are well represented
  CHECK(meeting < 3600);
  CHECK(coplanar_or_degenerate > 500);
}

TEST_CASE("opposite_sides_meet: equals its two segment tests, coplanar or not",
          "[triangle_intersection]") {
  const std::uint64_t seed = GENERATE(21u, 22u, 23u);
  std::mt19937_64 rng(seed);
  INFO("seed " << seed);
  auto corner = [&](bool flat) {
    return dvec3(double(rng() % 9), double(rng() % 9), flat ? 0.0 : double(rng() % 3));
  };
  int coplanar = 0, meeting = 0;
  for (int k = 0; k < 6000; ++k) {
    const bool flat = k % 2 == 0;  // all five corners in the plane z = 0
    const dvec3 v = corner(flat), a = corner(flat), b = corner(flat), c = corner(flat),
                d = corner(flat);
    if (is_collinear(v, a, b) || is_collinear(v, c, d)) continue;  // proper triangles only
    INFO("case " << k);
    const bool expected =
        segment_intersects_triangle(c, d, v, a, b) || segment_intersects_triangle(a, b, v, c, d);
    REQUIRE(opposite_sides_meet(v, a, b, c, d) == expected);
    coplanar += flat;
    meeting += expected;
  }
  CHECK(coplanar > 1000);
  CHECK(meeting > 300);
  CHECK(meeting < coplanar);
}
