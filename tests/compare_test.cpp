// Mesh comparison (src/mesh/compare.h): what it must accept (the same mesh, renumbered,
// with or without garbage) and what it must reject, each with a message a student can act on.

#include "mesh/compare.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/builder.h"
#include "mesh/errors.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"
#include "mesh/validate.h"

namespace dgp {
namespace {

using Catch::Matchers::Contains;

// The halfedge from the vertex at p to the vertex at q (exact positions), or null.
Halfedge halfedge_between(const Mesh& m, glm::dvec3 p, glm::dvec3 q) {
  for (Halfedge h : m.halfedges()) {
    if (h.vertex().position() == p && h.tip().position() == q) return h;
  }
  return {};
}

// Your halfedge's counterpart in `other`, found by the positions of its ends.
Halfedge same_place(const Mesh& other, Halfedge h) {
  return halfedge_between(other, h.vertex().position(), h.tip().position());
}

// The same mesh with vertices and faces shuffled (seeded) and each face's corners rotated.
Mesh shuffled(const Mesh& m, std::uint64_t seed) {
  const PolygonSoup soup = to_soup(m);
  std::mt19937_64 rng(seed);
  std::vector<Index> order(soup.positions.size());
  std::iota(order.begin(), order.end(), Index(0));
  std::shuffle(order.begin(), order.end(), rng);  // new vertex i is old order[i]
  std::vector<Index> new_of(order.size());
  PolygonSoup out;
  for (Index i = 0; i < order.size(); ++i) {
    new_of[order[i]] = i;
    out.positions.push_back(soup.positions[order[i]]);
  }
  std::vector<std::size_t> faces(soup.n_faces());
  std::iota(faces.begin(), faces.end(), std::size_t(0));
  std::shuffle(faces.begin(), faces.end(), rng);
  for (std::size_t f : faces) {
    std::vector<Index> corners;
    for (Index v : soup.face(f)) corners.push_back(new_of[v]);
    std::rotate(corners.begin(), corners.begin() + long(rng() % corners.size()), corners.end());
    out.add_face(corners);
  }
  return mesh_from_soup(out);
}

// m with a separate triangle far away (its vertices first, so every index shifts).
Mesh with_extra_triangle(const Mesh& m) {
  const PolygonSoup soup = to_soup(m);
  PolygonSoup out;
  out.positions = {{10, 0, 0}, {11, 0, 0}, {10, 1, 0}};
  out.positions.insert(out.positions.end(), soup.positions.begin(), soup.positions.end());
  out.add_face({0, 1, 2});
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    std::vector<Index> corners;
    for (Index v : soup.face(f)) corners.push_back(v + 3);
    out.add_face(corners);
  }
  return mesh_from_soup(out);
}

// A fan of five triangles around vertex 0: its only orientation-preserving automorphism is
// the identity, so the anchor is determined.
Mesh open_fan() {
  PolygonSoup soup;
  soup.positions.push_back({0, 0, 0});
  for (int i = 0; i < 6; ++i) soup.positions.push_back({std::cos(i * 0.5), std::sin(i * 0.5), 0});
  for (Index i = 1; i <= 5; ++i) soup.add_face({0, i, i + 1});
  return mesh_from_soup(soup);
}

// The unit square's two triangles, split along one diagonal or the other.
Mesh square(bool other_diagonal) {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  if (other_diagonal) {
    soup.add_face({0, 1, 3});
    soup.add_face({1, 2, 3});
  } else {
    soup.add_face({0, 1, 2});
    soup.add_face({0, 2, 3});
  }
  return mesh_from_soup(soup);
}

// grid(3, 3) with the diagonal of its middle cell flipped, built from a soup.
Mesh grid_with_middle_flip() {
  PolygonSoup soup = to_soup(grid(3, 3));
  PolygonSoup out;
  out.positions = soup.positions;
  auto id = [](Index i, Index j) { return j * 4 + i; };
  const Index a = id(1, 1), b = id(2, 1), c = id(2, 2), d = id(1, 2);
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    const bool middle = std::all_of(face.begin(), face.end(),
                                    [&](Index v) { return v == a || v == b || v == c || v == d; });
    if (!middle) out.add_face(face);
  }
  out.add_face({a, b, d});
  out.add_face({b, c, d});
  return mesh_from_soup(out);
}

TEST_CASE("compare accepts the same mesh", "[compare]") {
  const Mesh a = icosphere(1);
  const Mesh b = a;
  const CompareResult r = compare_meshes(a, a.halfedge(0), b, b.halfedge(0));
  CHECK(r.equal);
  CHECK(r.mismatch.empty());
  CHECK(r.max_distance == 0);
  CHECK(r.matched_halfedges == a.n_halfedges());
  for (Index v = 0; v < a.vertex_slots(); ++v) CHECK(r.vertex_map[v] == v);
}

TEST_CASE("compare accepts renumbered copies", "[compare]") {
  SECTION("shuffled soup of a mesh with boundary and polygons") {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      INFO("seed " << seed);
      const Mesh a = cylinder(6, 3);  // quads, two boundary loops
      const Mesh b = shuffled(a, seed);
      REQUIRE(validate(b).ok());
      const Halfedge anchor = same_place(b, a.halfedge(5));
      REQUIRE(anchor);
      const CompareResult r = compare_meshes(a, a.halfedge(5), b, anchor);
      INFO(r.mismatch);
      CHECK(r.equal);
      CHECK(compare_meshes_any_anchor(a, a.halfedge(5), b).equal);
    }
  }
  SECTION("garbage is ignored, and garbage collection changes nothing") {
    Mesh a = with_extra_triangle(grid(2, 2));
    for (Face f : a.faces()) {
      if (f.index() == 0) a.erase(f);
    }
    for (Index e = 0; e < 3; ++e) a.erase(a.edge(e));
    for (Index v = 0; v < 3; ++v) a.erase(a.vertex(v));
    REQUIRE(a.has_garbage());
    REQUIRE(validate(a).ok());
    const Mesh b = grid(2, 2);
    const Halfedge anchor = same_place(a, b.halfedge(0));
    REQUIRE(anchor);
    const CompareResult r = compare_meshes(a, anchor, b, b.halfedge(0));
    INFO(r.mismatch);
    CHECK(r.equal);
    const Remap remap = a.garbage_collection();
    const CompareResult after =
        compare_meshes(a, a.halfedge(remap.halfedge(anchor.index())), b, b.halfedge(0));
    INFO(after.mismatch);
    CHECK(after.equal);
  }
}

TEST_CASE("compare names a flipped edge", "[compare]") {
  SECTION("at the anchor") {
    const Mesh a = square(true);
    const Mesh b = square(false);
    const CompareResult r = compare_meshes(a, halfedge_between(a, {0, 0, 0}, {1, 0, 0}), b,
                                           halfedge_between(b, {0, 0, 0}, {1, 0, 0}));
    CHECK_FALSE(r.equal);
    CHECK(r.mismatch ==
          "at the anchor, your vertex v0 has 2 neighbours but the expected "
          "vertex has 3");
  }
  SECTION("away from the anchor, with the path to it") {
    const Mesh a = grid_with_middle_flip();
    const Mesh b = grid(3, 3);
    const CompareResult r = compare_meshes(a, halfedge_between(a, {0, 0, 0}, {1. / 3, 0, 0}), b,
                                           halfedge_between(b, {0, 0, 0}, {1. / 3, 0, 0}));
    CHECK_FALSE(r.equal);
    CHECK_THAT(r.mismatch, Contains("after following ") && Contains("from the anchor, your "));
    CHECK_THAT(r.mismatch, Contains("neighbours but the expected vertex has") ||
                               Contains("corners but the expected face has") ||
                               Contains("connected differently"));
  }
}

TEST_CASE("compare reports a moved vertex with its distance", "[compare]") {
  const Mesh b = grid(2, 2);
  Mesh a = b;
  a.vertex(4).set_position(a.vertex(4).position() + glm::dvec3(0, 0, 0.5));
  const CompareResult r = compare_meshes(a, a.halfedge(0), b, b.halfedge(0));
  CHECK_FALSE(r.equal);
  CHECK(r.mismatch ==
        "vertex v4 is at (0.5, 0.5, 0.5) but the expected vertex is at "
        "(0.5, 0.5, 0) (distance 0.5 > tolerance 1e-09)");
  CHECK(r.max_distance == 0.5);
  SECTION("tolerances: absolute and relative to the bounding-box diagonal") {
    CHECK(compare_meshes(a, a.halfedge(0), b, b.halfedge(0), {.tolerance = 0.5}).equal);
    CHECK_FALSE(compare_meshes(a, a.halfedge(0), b, b.halfedge(0), {.tolerance = 0.4}).equal);
    // The diagonal of the unit square is sqrt(2): 0.36 * 1.414 = 0.51 > 0.5.
    const CompareResult relative =
        compare_meshes(a, a.halfedge(0), b, b.halfedge(0), {.tolerance = 0.36, .relative = true});
    CHECK(relative.equal);
    CHECK(relative.tolerance == Approx(0.36 * std::sqrt(2.0)).epsilon(1e-12));
    CHECK(compare_meshes(a, a.halfedge(0), b, b.halfedge(0), {.compare_positions = false}).equal);
  }
}

TEST_CASE("compare detects different counts", "[compare]") {
  SECTION("an extra component") {
    const Mesh a = with_extra_triangle(grid(2, 2));
    const Mesh b = grid(2, 2);
    const Halfedge anchor = same_place(a, b.halfedge(0));
    const CompareResult r = compare_meshes(a, anchor, b, b.halfedge(0));
    CHECK_FALSE(r.equal);
    CHECK_THAT(r.mismatch, Contains("your mesh has 1 face that the expected mesh does not "
                                    "(e.g. f0)"));
    const CompareResult back = compare_meshes(b, b.halfedge(0), a, anchor);
    CHECK_THAT(back.mismatch, Contains("the expected mesh has 1 face that your mesh does not "
                                       "(e.g. expected f0)"));
  }
  SECTION("a bigger grid: the counts are named") {
    const Mesh a = grid(3, 2);
    const Mesh b = grid(2, 2);
    const CompareResult r = compare_meshes_any_anchor(a, a.halfedge(0), b);
    CHECK_FALSE(r.equal);
    CHECK_THAT(r.mismatch, Contains("(your mesh: 12 vertices, 23 edges, 12 faces; expected: 9 "
                                    "vertices, 16 edges, 8 faces)"));
  }
}

TEST_CASE("compare tells boundary from interior", "[compare]") {
  const Mesh closed = tetrahedron();
  PolygonSoup soup = to_soup(closed);
  PolygonSoup three;
  three.positions = soup.positions;
  for (std::size_t f = 1; f < soup.n_faces(); ++f) three.add_face(soup.face(f));
  const Mesh open = mesh_from_soup(three);
  const Halfedge h = open.halfedges().begin().operator*();
  const CompareResult r = compare_meshes(open, h, closed, same_place(closed, h));
  CHECK_FALSE(r.equal);
  CHECK_THAT(r.mismatch, Contains("on the boundary"));
}

TEST_CASE("compare depends on the anchor", "[compare]") {
  const Mesh a = open_fan();
  const Mesh b = shuffled(a, 11);
  const Halfedge mine = halfedge_between(a, a.vertex(0).position(), a.vertex(1).position());
  const Halfedge right = same_place(b, mine);
  const Halfedge wrong = halfedge_between(b, a.vertex(0).position(), a.vertex(2).position());
  REQUIRE(right);
  REQUIRE(wrong);
  const CompareOptions connectivity{.compare_positions = false};
  CHECK(compare_meshes(a, mine, b, right, connectivity).equal);
  const CompareResult r = compare_meshes(a, mine, b, wrong, connectivity);
  CHECK_FALSE(r.equal);
  CHECK_FALSE(r.mismatch.empty());
  SECTION("any-anchor finds the right one") {
    const CompareResult any = compare_meshes_any_anchor(a, mine, b);
    INFO(any.mismatch);
    CHECK(any.equal);
    CHECK(any.halfedge_map[mine.index()] == right.index());
  }
  SECTION("a symmetric mesh matches structurally anywhere, but not in position") {
    const Mesh cube_a = cube();
    const Mesh cube_b = cube();
    CHECK(
        compare_meshes(cube_a, cube_a.halfedge(0), cube_b, cube_b.halfedge(6), connectivity).equal);
    const CompareResult moved =
        compare_meshes(cube_a, cube_a.halfedge(0), cube_b, cube_b.halfedge(6));
    CHECK_FALSE(moved.equal);
    CHECK_THAT(moved.mismatch, Contains("distance"));
  }
}

TEST_CASE("compare rejects bad anchors", "[compare]") {
  const Mesh a = tetrahedron();
  const Mesh b = tetrahedron();
  CHECK_THROWS_AS(compare_meshes(a, a.halfedge(999), b, b.halfedge(0)), InvalidInput);
  CHECK_THROWS_AS(compare_meshes(a, b.halfedge(0), b, b.halfedge(0)), InvalidInput);
}

TEST_CASE("identical_records tells a bit-for-bit copy from any change", "[compare][records]") {
  const Mesh mesh = icosphere(1);
  Mesh copy = mesh;
  CHECK(identical_records(mesh, copy));
  SECTION("a position moved by one ulp") {
    const glm::dvec3 p = copy.vertex(0).position();
    copy.vertex(0).set_position({std::nextafter(p.x, 2.0), p.y, p.z});
    CHECK_FALSE(identical_records(mesh, copy));
  }
  SECTION("a vertex's halfedge rotated") {
    const Vertex v = copy.vertex(3);
    v.set_halfedge(v.halfedge().twin().next());
    CHECK_FALSE(identical_records(mesh, copy));
  }
  SECTION("an allocation") {
    copy.new_vertex({0, 0, 0});
    CHECK_FALSE(identical_records(mesh, copy));
  }
}

}  // namespace
}  // namespace dgp
