// Protects the basic geometry (geometry.h): normals, areas, angles, cotan weights, lengths and
// bounds on shapes with known answers, the convergence lessons of the notes (icosphere and
// Schwarz lantern areas), and that degenerate input yields zeros, never NaN.
#include "mesh/geometry.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "fixtures.h"
#include "mesh/builder.h"
#include "mesh/primitives.h"

using namespace dgp;
using namespace dgp::test;

namespace {

constexpr double kPi = std::numbers::pi;

// The halfedge of face f that starts at vertex v.
Halfedge corner(const Mesh& mesh, Index f, Index v) {
  for (Halfedge h : mesh.face(f).halfedges())
    if (h.vertex().index() == v) return h;
  FAIL("vertex " << v << " is not a corner of face " << f);
  return {};
}

// The edge joining vertices a and b.
Edge edge_between(const Mesh& mesh, Index a, Index b) {
  for (Halfedge h : mesh.vertex(a).outgoing())
    if (h.tip().index() == b) return h.edge();
  FAIL("no edge " << a << "-" << b);
  return {};
}

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The Schwarz lantern's area in closed form: 2 n m triangles of base 2 sin(pi / n) and height
// sqrt((1 / m)^2 + (1 - cos(pi / n))^2) on the unit cylinder of height 1.
double lantern_area(int n, int m) {
  return 2.0 * n * m * std::sin(kPi / n) * std::hypot(1.0 / m, 1.0 - std::cos(kPi / n));
}

}  // namespace

TEST_CASE("triangle normals, areas and angles", "[geometry][face]") {
  // A 3-4-5 right triangle in the xy plane, counter-clockwise from +z, right angle at 0.
  const Mesh m = from_faces({{0, 0, 0}, {4, 0, 0}, {0, 3, 0}}, {{0, 1, 2}});
  const Face f = m.face(0);
  CHECK(glm::distance(face_normal(f), glm::dvec3(0, 0, 1)) < 1e-15);
  CHECK(face_area(f) == Approx(6.0).epsilon(1e-15));
  CHECK(glm::distance(face_centroid(f), glm::dvec3(4.0 / 3, 1.0, 0)) < 1e-15);
  CHECK(corner_angle(corner(m, 0, 0)) == Approx(kPi / 2).epsilon(1e-15));
  CHECK(corner_angle(corner(m, 0, 1)) == Approx(std::atan2(3.0, 4.0)).epsilon(1e-15));
  CHECK(corner_angle(corner(m, 0, 2)) == Approx(std::atan2(4.0, 3.0)).epsilon(1e-15));
  CHECK(edge_length(edge_between(m, 1, 2)) == Approx(5.0).epsilon(1e-15));

  SECTION("a face far from the origin keeps its digits") {
    const glm::dvec3 far(1e8, -2e8, 3e7);
    const Mesh moved =
        from_faces({far, far + glm::dvec3(4, 0, 0), far + glm::dvec3(0, 3, 0)}, {{0, 1, 2}});
    CHECK(face_area(moved.face(0)) == Approx(6.0).epsilon(1e-9));
  }
}

TEST_CASE("corner angles of every triangle sum to pi", "[geometry][face]") {
  for (NamedMesh& m : triangle_meshes()) {
    INFO(m.name);
    for (Face f : m.mesh.faces()) {
      double sum = 0.0;
      for (Halfedge h : f.halfedges()) sum += corner_angle(h);
      CHECK(sum == Approx(kPi).epsilon(1e-12));
    }
  }
}

TEST_CASE("polygon areas and normals (Newell)", "[geometry][face]") {
  SECTION("unit cube: six faces of area 1 with axis normals, total 6") {
    const Mesh c = cube();
    for (Face f : c.faces()) {
      CHECK(face_area(f) == Approx(1.0).epsilon(1e-15));
      const glm::dvec3 n = face_normal(f), centre = face_centroid(f);
      CHECK(glm::distance(n, 2.0 * centre) < 1e-15);  // centre of a face is n / 2
    }
    CHECK(surface_area(c) == Approx(6.0).epsilon(1e-15));
  }
  SECTION("regular hexagon of side 1: area 3 sqrt(3) / 2") {
    std::vector<glm::dvec3> ring;
    for (int i = 0; i < 6; ++i) ring.push_back({std::cos(i * kPi / 3), std::sin(i * kPi / 3), 0});
    const Mesh hex = from_faces(ring, {{0, 1, 2, 3, 4, 5}});
    CHECK(face_area(hex.face(0)) == Approx(3 * std::sqrt(3.0) / 2).epsilon(1e-14));
    CHECK(glm::distance(face_normal(hex.face(0)), glm::dvec3(0, 0, 1)) < 1e-15);
    for (Halfedge h : hex.face(0).halfedges())
      CHECK(corner_angle(h) == Approx(2 * kPi / 3).epsilon(1e-14));
  }
  SECTION("a non-convex L-shape: area 3, its reflex corner reads as 90 degrees") {
    const Mesh l = from_faces({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},
                              {{0, 1, 2, 3, 4, 5}});
    CHECK(face_area(l.face(0)) == Approx(3.0).epsilon(1e-15));
    CHECK(corner_angle(corner(l, 0, 3)) == Approx(kPi / 2).epsilon(1e-15));
  }
}

TEST_CASE("cotan weights of known configurations", "[geometry][cotan]") {
  SECTION("unit square split along a diagonal") {
    // Vertices 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1); diagonal 0-2.
    const Mesh sq =
        from_faces({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
    CHECK(cotan_weight(edge_between(sq, 0, 2)) == Approx(0.0).margin(1e-15));   // two right angles
    CHECK(cotan_weight(edge_between(sq, 0, 1)) == Approx(0.5).epsilon(1e-15));  // 45 deg, boundary
    CHECK(cotan_weight(edge_between(sq, 2, 3)) == Approx(0.5).epsilon(1e-15));
  }
  SECTION("two equilateral triangles: 1 / sqrt(3) on the shared edge") {
    const double h = std::sqrt(3.0) / 2;
    const Mesh rhombus =
        from_faces({{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}, {0.5, -h, 0}}, {{0, 1, 2}, {1, 0, 3}});
    CHECK(cotan_weight(edge_between(rhombus, 0, 1)) == Approx(1 / std::sqrt(3.0)).epsilon(1e-14));
    CHECK(cotan_weight(edge_between(rhombus, 1, 2)) == Approx(0.5 / std::sqrt(3.0)).epsilon(1e-14));
  }
  SECTION("an obtuse opposite angle gives a negative cotangent") {
    const Mesh flat =
        from_faces({{-1, 0, 0}, {1, 0, 0}, {0, 0.2, 0}, {0, -0.2, 0}}, {{0, 1, 2}, {1, 0, 3}});
    const double cot_top = (0.2 * 0.2 - 1.0) / (2 * 0.2);  // dot / |cross| at (0, 0.2)
    CHECK(cotan_weight(edge_between(flat, 0, 1)) == Approx(cot_top).epsilon(1e-14));
  }
  SECTION("sum of w_e |e|^2 is twice the area on every triangle mesh") {
    for (NamedMesh& m : triangle_meshes()) {
      INFO(m.name);
      double sum = 0.0;
      for (Edge e : m.mesh.edges()) sum += cotan_weight(e) * std::pow(edge_length(e), 2);
      CHECK(sum == Approx(2 * surface_area(m.mesh)).epsilon(1e-12));
    }
  }
  SECTION("linear precision: sum of w_ij (p_j - p_i) vanishes inside a planar mesh") {
    for (const Mesh& m : {grid(4, 3), disk(3, 6), disk(2, 5)}) {
      for (Vertex v : m.vertices()) {
        if (v.is_boundary()) continue;
        glm::dvec3 sum(0.0);
        for (Halfedge h : v.outgoing())
          sum += cotan_weight(h.edge()) * (h.tip().position() - v.position());
        CHECK(glm::length(sum) < 1e-12);
      }
    }
  }
  SECTION("a face that is not a triangle is refused") {
    const Mesh q = grid(1, 1, false);
    CHECK_THROWS_AS(cotan_weight(q.edge(0)), InvalidInput);
  }
}

TEST_CASE("vertex normals", "[geometry][normals]") {
  SECTION("cube corners: both weightings give the diagonal direction") {
    const Mesh c = cube();
    for (Vertex v : c.vertices()) {
      const glm::dvec3 expected = glm::normalize(v.position());
      CHECK(glm::distance(vertex_normal_angle_weighted(v), expected) < 1e-15);
      CHECK(glm::distance(vertex_normal_area_weighted(v), expected) < 1e-15);
    }
  }
  SECTION("icosphere normals point along the radius") {
    const Mesh s = icosphere(3);
    for (Vertex v : s.vertices()) {
      CHECK(glm::dot(vertex_normal_angle_weighted(v), v.position()) > 1 - 1e-4);
      CHECK(glm::dot(vertex_normal_area_weighted(v), v.position()) > 1 - 1e-4);
    }
  }
  SECTION("flat meshes, boundary included, have normal +z") {
    for (const Mesh& m : {grid(3, 2), grid(2, 2, false), disk(2, 6)})
      for (Vertex v : m.vertices()) {
        CHECK(glm::distance(vertex_normal_angle_weighted(v), glm::dvec3(0, 0, 1)) < 1e-14);
        CHECK(glm::distance(vertex_normal_area_weighted(v), glm::dvec3(0, 0, 1)) < 1e-14);
      }
  }
  SECTION("every normal is unit length on the fixture meshes") {
    for (NamedMesh& m : all_meshes()) {
      INFO(m.name);
      for (Vertex v : m.mesh.vertices()) {
        CHECK(glm::length(vertex_normal_angle_weighted(v)) == Approx(1.0).epsilon(1e-12));
        CHECK(glm::length(vertex_normal_area_weighted(v)) == Approx(1.0).epsilon(1e-12));
      }
      for (Face f : m.mesh.faces())
        CHECK(glm::length(face_normal(f)) == Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("degenerate input gives zeros, never NaN", "[geometry][degenerate]") {
  // Face 0 is collapsed to a point, face 1 is a sliver of collinear points; vertex 6 is isolated.
  PolygonSoup soup;
  soup.positions = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  soup.add_face({0, 1, 2});
  soup.add_face({3, 4, 5});
  const Mesh m = mesh_from_soup(soup);
  for (Face f : m.faces()) {
    CHECK(face_normal(f) == glm::dvec3(0.0));
    CHECK(face_area(f) == 0.0);
    CHECK(is_finite(face_centroid(f)));
    for (Halfedge h : f.halfedges()) CHECK(std::isfinite(corner_angle(h)));
  }
  for (Halfedge h : m.face(0).halfedges()) CHECK(corner_angle(h) == 0.0);
  for (Edge e : m.edges()) {
    CHECK(std::isfinite(cotan_weight(e)));
    CHECK(std::isfinite(edge_length(e)));
  }
  for (Vertex v : m.vertices()) {
    CHECK(is_finite(vertex_normal_angle_weighted(v)));
    CHECK(is_finite(vertex_normal_area_weighted(v)));
  }
  CHECK(vertex_normal_area_weighted(m.vertex(6)) == glm::dvec3(0.0));
  CHECK(vertex_normal_angle_weighted(m.vertex(0)) == glm::dvec3(0.0));
  CHECK(surface_area(m) == 0.0);
}

TEST_CASE("bounding box and mean edge length", "[geometry][mesh]") {
  const Mesh c = cube();
  const BoundingBox box = bounding_box(c);
  CHECK(box.min == glm::dvec3(-0.5));
  CHECK(box.max == glm::dvec3(0.5));
  CHECK(box.diagonal() == Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(mean_edge_length(c) == Approx(1.0).epsilon(1e-15));
  // grid(2, 2): 12 axis edges of 1/2 and 4 diagonals of sqrt(2)/2.
  CHECK(mean_edge_length(grid(2, 2)) ==
        Approx((12 * 0.5 + 4 * std::sqrt(0.5)) / 16).epsilon(1e-15));

  const Mesh empty;
  CHECK(bounding_box(empty).diagonal() == 0.0);
  CHECK(mean_edge_length(empty) == 0.0);
  CHECK(surface_area(empty) == 0.0);
}

TEST_CASE("surface areas of known shapes", "[geometry][area]") {
  SECTION("icosphere area converges toward 4 pi from below") {
    double previous_error = 4 * kPi;
    for (int level = 0; level <= 4; ++level) {
      INFO("level " << level);
      const double error = 4 * kPi - surface_area(icosphere(level));
      CHECK(error > 0);
      CHECK(error < previous_error / 3);  // each level cuts the error about fourfold
      previous_error = error;
    }
    CHECK(previous_error < 4 * kPi * 2e-3);
  }
  SECTION("open cylinder: n * 2 sin(pi / n) * h, tending to 2 pi r h") {
    for (int n : {3, 8, 64})
      CHECK(surface_area(cylinder(n, 3)) == Approx(2 * n * std::sin(kPi / n)).epsilon(1e-13));
    CHECK(surface_area(cylinder(256, 1)) == Approx(2 * kPi).epsilon(1e-4));
  }
  SECTION("torus area tends to 4 pi^2 R r") {
    CHECK(surface_area(torus(96, 48, 1.0, 0.35)) == Approx(4 * kPi * kPi * 0.35).epsilon(2e-3));
  }
}

TEST_CASE("Schwarz lantern: area depends on how slices and stacks grow",
          "[geometry][area][lantern]") {
  const double cylinder_area = 2 * kPi;  // radius 1, height 1
  SECTION("the closed form holds") {
    for (auto [n, m] : {std::pair{3, 1}, {8, 4}, {10, 100}})
      CHECK(surface_area(schwarz_lantern(n, m)) == Approx(lantern_area(n, m)).epsilon(1e-12));
  }
  SECTION("stacks = slices converges to the cylinder's area") {
    double previous = 1e300;
    for (int n : {8, 16, 32, 64}) {
      const double error = std::abs(surface_area(schwarz_lantern(n, n)) - cylinder_area);
      CHECK(error < previous);
      previous = error;
    }
    CHECK(previous < 0.01 * cylinder_area);
  }
  SECTION("stacks = slices^3 grows away from it without bound") {
    double previous = 0.0;
    for (int n : {4, 6, 8}) {
      INFO("slices " << n << ", stacks " << n * n * n);
      const double area = surface_area(schwarz_lantern(n, n * n * n));
      CHECK(area > previous);
      CHECK(area > 1.5 * cylinder_area);
      previous = area;
    }
    CHECK(previous > 30 * cylinder_area);  // every vertex on the cylinder, area 30 times too big
  }
}
