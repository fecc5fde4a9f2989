// Protects mesh-to-mesh distances (src/query/distance.h): a mesh is at distance 0 from
// itself, a translated copy at the translation, results depend only on the seed, and the
// sampling is uniform by area.
#include "query/distance.h"

#include <cmath>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "mesh/errors.h"
#include "mesh/geometry.h"
#include "query_scenes.h"

using namespace dgp;
using namespace dgp::query;
using namespace dgp::test;

namespace {

Mesh translated(Mesh mesh, const glm::dvec3& t) {
  for (Vertex v : mesh.vertices()) v.set_position(v.position() + t);
  return mesh;
}

}  // namespace

TEST_CASE("distance of a mesh to itself is zero", "[query][distance]") {
  for (NamedMesh& m : closed_triangle_meshes()) {
    INFO(m.name);
    const MeshDistance d = mesh_distance(m.mesh, m.mesh, {2000, 3});
    CHECK(d.hausdorff < 1e-12);
    CHECK(d.mean < 1e-12);
    CHECK(d.rms < 1e-12);
    CHECK(d.samples == 2000);
    CHECK(d.diagonal == Approx(bounding_box(m.mesh).diagonal()));
  }
}

TEST_CASE("distance to a translated copy is the translation", "[query][distance]") {
  SECTION("a plane moved along its normal: every point at exactly that distance") {
    const Mesh plane = grid(8, 8);
    const MeshDistance d = mesh_distance(plane, translated(plane, {0, 0, 0.125}), {5000, 1});
    CHECK(d.hausdorff == Approx(0.125).epsilon(1e-12));
    CHECK(d.hausdorff_a_to_b == Approx(0.125).epsilon(1e-12));
    CHECK(d.hausdorff_b_to_a == Approx(0.125).epsilon(1e-12));
    CHECK(d.mean == Approx(0.125).epsilon(1e-12));
    CHECK(d.rms == Approx(0.125).epsilon(1e-12));
    CHECK(d.relative(d.hausdorff) == Approx(0.125 / std::sqrt(2.0)).epsilon(1e-12));
  }
  SECTION("convex polytopes: the Hausdorff distance is the length of the translation") {
    const glm::dvec3 t(0.3, -0.2, 0.1);
    for (NamedMesh& m : closed_triangle_meshes()) {
      if (m.name.rfind("torus", 0) == 0 || m.name.find("jittered") != std::string::npos)
        continue;  // not convex
      INFO(m.name);
      const MeshDistance d = mesh_distance(m.mesh, translated(m.mesh, t), {5000, 2});
      CHECK(d.hausdorff == Approx(glm::length(t)).epsilon(1e-9));
      CHECK(d.mean <= glm::length(t) + 1e-12);
      CHECK(d.rms <= glm::length(t) + 1e-12);
      CHECK(d.mean > 0);
    }
  }
}

TEST_CASE("distance depends only on the seed", "[query][distance]") {
  const Mesh a = icosphere(2), b = jittered(icosphere(2), 0.3, 5);
  const MeshDistance one = mesh_distance(a, b, {3000, 9}), two = mesh_distance(a, b, {3000, 9});
  CHECK(one.mean == two.mean);
  CHECK(one.hausdorff == two.hausdorff);
  const MeshDistance other = mesh_distance(a, b, {3000, 10});
  CHECK(other.mean != one.mean);
  CHECK(other.mean == Approx(one.mean).epsilon(0.1));
}

TEST_CASE("surface samples are uniform by area", "[query][distance]") {
  // Two triangles of areas 1/2 and 3/2 side by side: a quarter of the points in the first.
  const Mesh m = from_faces({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 3, 0}}, {{0, 1, 2}, {1, 3, 2}});
  const std::vector<glm::dvec3> points = sample_surface(m, 100000, 4);
  REQUIRE(points.size() == 100000);
  std::size_t in_first = 0;
  for (const glm::dvec3& p : points) {
    CHECK(p.z == 0);
    in_first += p.x + p.y <= 1 ? 1 : 0;
  }
  // Binomial(10^5, 1/4): standard deviation 137, so 1% is over 7 of them.
  CHECK(double(in_first) / points.size() == Approx(0.25).margin(0.01));
}

TEST_CASE("distance refuses meshes without faces", "[query][distance]") {
  Mesh lone;
  lone.new_vertex({0, 0, 0});
  CHECK_THROWS_AS(mesh_distance(lone, icosphere(0)), InvalidInput);
  CHECK_THROWS_AS(mesh_distance(icosphere(0), Mesh()), InvalidInput);
  CHECK_THROWS_AS(sample_surface(icosphere(0), 200'000'000, 1), InvalidInput);
}
