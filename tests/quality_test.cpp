// Protects the quality statistics (quality.h): topology (Euler characteristic, genus,
// boundary loops, components), valence, angle, edge-length and Delaunay statistics on meshes
// with known answers, and the text table `dgp info` prints.
#include "mesh/quality.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fixtures.h"
#include "mesh/builder.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"

using namespace dgp;
using namespace dgp::test;

namespace {

// A thin rhombus, two triangles: the shared edge is the long diagonal (opposite angles near
// 157 degrees each, not Delaunay) or the short one (opposite angles near 23, Delaunay).
Mesh rhombus(bool long_diagonal) {
  const std::vector<glm::dvec3> p = {{-1, 0, 0}, {1, 0, 0}, {0, 0.2, 0}, {0, -0.2, 0}};
  if (long_diagonal) return from_faces(p, {{0, 1, 2}, {1, 0, 3}});
  return from_faces(p, {{3, 2, 0}, {2, 3, 1}});
}

bool all_finite(const QualityStats& q) {
  for (double x :
       {q.valence_deviation, q.min_angle_degrees, q.max_angle_degrees, q.mean_angle_degrees,
        q.mean_edge_length, q.edge_length_stddev, q.delaunay_fraction, q.surface_area})
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

TEST_CASE("topology of the fixture meshes", "[quality][topology]") {
  for (NamedMesh& m : all_meshes()) {
    INFO(m.name);
    const Topology t = topology(m.mesh);
    CHECK(t.vertices == m.mesh.n_vertices());
    CHECK(t.edges == m.mesh.n_edges());
    CHECK(t.faces == m.mesh.n_faces());
    CHECK(t.euler_characteristic == long(t.vertices) - long(t.edges) + long(t.faces));
    CHECK(t.components == 1);
    CHECK(t.euler_characteristic == 2 - 2 * t.genus - long(t.boundary_loops));
    const bool is_torus = m.name.find("torus") != std::string::npos;
    CHECK(t.genus == (is_torus ? 1 : 0));
  }
  for (NamedMesh& m : closed_triangle_meshes()) CHECK(topology(m.mesh).boundary_loops == 0);
  for (NamedMesh& m : boundary_meshes()) CHECK(topology(m.mesh).boundary_loops >= 1);
  for (NamedMesh& m : triangle_meshes()) CHECK(topology(m.mesh).triangle_mesh);
  for (NamedMesh& m : polygon_meshes()) CHECK_FALSE(topology(m.mesh).triangle_mesh);
}

TEST_CASE("topology sums over components and ignores isolated vertices", "[quality][topology]") {
  SECTION("two disjoint triangles") {
    const Mesh two = from_faces({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}},
                                {{0, 1, 2}, {3, 4, 5}});
    const Topology t = topology(two);
    CHECK(t.components == 2);
    CHECK(t.boundary_loops == 2);
    CHECK(t.euler_characteristic == 2);
    CHECK(t.genus == 0);
  }
  SECTION("a torus and a sphere together: genus 1") {
    PolygonSoup soup;
    for (const Mesh& part : {torus(6, 4), cube()}) {
      const Index base = Index(soup.positions.size());
      soup.positions.insert(soup.positions.end(), part.positions().begin(), part.positions().end());
      for (Face f : part.faces()) {
        std::vector<Index> corners;
        for (Vertex v : f.vertices()) corners.push_back(base + v.index());
        soup.add_face(corners);
      }
    }
    const Topology t = topology(mesh_from_soup(soup));
    CHECK(t.components == 2);
    CHECK(t.euler_characteristic == 2);
    CHECK(t.genus == 1);
  }
  SECTION("an isolated vertex is a component but not a surface") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 3}};
    soup.add_face({0, 1, 2});
    const Topology t = topology(mesh_from_soup(soup));
    CHECK(t.components == 2);
    CHECK(t.euler_characteristic == 2);
    CHECK(t.genus == 0);
  }
  SECTION("the empty mesh") {
    const Topology t = topology(Mesh{});
    CHECK(t.vertices == 0);
    CHECK(t.components == 0);
    CHECK(t.genus == 0);
    CHECK_FALSE(t.triangle_mesh);
  }
}

TEST_CASE("valence statistics", "[quality][valence]") {
  SECTION("icosphere: deviation is 12 valence-5 vertices out of all") {
    const QualityStats q = quality(icosphere(2));
    CHECK(q.valence_deviation == Approx(12.0 / 162).epsilon(1e-15));
  }
  SECTION("triangle grid: regular inside and along the sides, off at the corners") {
    // Corners (0,0) and (1,1) have valence 3, the other two 2; target 4 on the boundary.
    const QualityStats q = quality(grid(3, 3));
    CHECK(q.valence_histogram == std::map<int, std::size_t>{{2, 2}, {3, 2}, {4, 8}, {6, 4}});
    CHECK(q.valence_deviation == Approx((2 * 2 + 2 * 1) / 16.0).epsilon(1e-15));
  }
  SECTION("torus of quads: valence 4 everywhere, 2 from the triangle target") {
    CHECK(quality(torus(5, 4)).valence_deviation == Approx(2.0).epsilon(1e-15));
  }
}

TEST_CASE("angle and edge-length statistics", "[quality][angles]") {
  SECTION("triangle grid: right isosceles triangles") {
    const QualityStats q = quality(grid(4, 4));
    CHECK(q.min_angle_degrees == Approx(45.0).epsilon(1e-12));
    CHECK(q.max_angle_degrees == Approx(90.0).epsilon(1e-12));
    CHECK(q.mean_angle_degrees == Approx(60.0).epsilon(1e-12));
  }
  SECTION("every triangle mesh has mean angle 60") {
    for (NamedMesh& m : triangle_meshes()) {
      INFO(m.name);
      CHECK(quality(m.mesh).mean_angle_degrees == Approx(60.0).epsilon(1e-12));
    }
  }
  SECTION("cube: all right angles, unit edges") {
    const QualityStats q = quality(cube());
    CHECK(q.min_angle_degrees == Approx(90.0).epsilon(1e-12));
    CHECK(q.max_angle_degrees == Approx(90.0).epsilon(1e-12));
    CHECK(q.mean_edge_length == Approx(1.0).epsilon(1e-15));
    CHECK(q.edge_length_stddev == Approx(0.0).margin(1e-15));
    CHECK(q.surface_area == Approx(6.0).epsilon(1e-15));
  }
  SECTION("grid(2, 2): 12 edges of 1/2 and 4 of sqrt(2)/2") {
    const QualityStats q = quality(grid(2, 2));
    const double a = 0.5, b = std::sqrt(0.5), mean = (12 * a + 4 * b) / 16;
    const double variance = (12 * (a - mean) * (a - mean) + 4 * (b - mean) * (b - mean)) / 16;
    CHECK(q.mean_edge_length == Approx(mean).epsilon(1e-14));
    CHECK(q.edge_length_stddev == Approx(std::sqrt(variance)).epsilon(1e-12));
  }
}

TEST_CASE("Delaunay fraction", "[quality][delaunay]") {
  SECTION("a regular grid is 100% Delaunay (its diagonals are the cocircular case)") {
    for (const Mesh& g : {grid(5, 5), grid(7, 3)}) {
      const QualityStats q = quality(g);
      CHECK(q.delaunay_fraction == 1.0);
      std::size_t interior = 0;
      for (Edge e : g.edges()) interior += !e.is_boundary();
      CHECK(q.delaunay_edges == interior);
    }
  }
  SECTION("a skinny rhombus: the long diagonal is not Delaunay, the short one is") {
    const QualityStats flipped = quality(rhombus(true));
    CHECK(flipped.delaunay_edges == 1);
    CHECK(flipped.delaunay_fraction == 0.0);
    CHECK(quality(rhombus(false)).delaunay_fraction == 1.0);
  }
  SECTION("convex closed shapes are Delaunay") {
    CHECK(quality(tetrahedron()).delaunay_fraction == 1.0);
    CHECK(quality(icosphere(2)).delaunay_fraction == 1.0);
  }
  SECTION("polygon meshes: only edges between two triangles count") {
    const QualityStats quads = quality(torus(6, 4));
    CHECK(quads.delaunay_edges == 0);
    CHECK(quads.delaunay_fraction == 1.0);  // vacuous
    // uv_sphere(6, 4): the edges inside the two triangle caps (6 each).
    CHECK(quality(uv_sphere(6, 4)).delaunay_edges == 12);
  }
}

TEST_CASE("quality of degenerate and empty meshes is finite", "[quality][degenerate]") {
  const Mesh collapsed =
      from_faces({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 2}}, {{0, 1, 2}, {1, 0, 3}});
  CHECK(all_finite(quality(collapsed)));
  const QualityStats empty = quality(Mesh{});
  CHECK(all_finite(empty));
  CHECK(empty.valence_histogram.empty());
  CHECK(empty.surface_area == 0.0);
}

TEST_CASE("the quality table", "[quality][table]") {
  const Mesh c = cube();
  const std::string table = format_quality_table(topology(c), quality(c));
  INFO(table);
  using Catch::Matchers::Contains;
  CHECK_THAT(table, Contains("  vertices              8\n"));
  CHECK_THAT(table, Contains("  faces                 6 (polygons)\n"));
  CHECK_THAT(table, Contains("  euler characteristic  2\n"));
  CHECK_THAT(table, Contains("  genus                 0\n"));
  CHECK_THAT(table, Contains("  valence (count)       3:8\n"));
  CHECK_THAT(table, Contains("min 90.00  mean 90.00  max 90.00"));
  CHECK_THAT(table, Contains("n/a"));
  CHECK_THAT(table, Contains("  surface area          6\n"));
  CHECK(table.find("nan") == std::string::npos);

  SECTION("every row puts its value in the same column") {
    std::istringstream lines(format_quality_table(topology(grid(3, 3)), quality(grid(3, 3))));
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
      INFO(line);
      if (line.rfind("  ", 0) != 0) continue;  // a section title
      REQUIRE(line.size() > 24);
      CHECK(line[23] == ' ');
      CHECK(line[24] != ' ');
      ++rows;
    }
    CHECK(rows == 13);
  }
  SECTION("Delaunay row shows a percentage on triangle meshes") {
    CHECK_THAT(format_quality_table(topology(grid(2, 2)), quality(grid(2, 2))),
               Contains("100.0% of"));
  }
}
