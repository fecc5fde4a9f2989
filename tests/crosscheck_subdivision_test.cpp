// The subdivision cross-check (src/crosscheck/subdivision_check.h): the reference's Loop
// and Catmull-Clark agree with OpenMesh's LoopT and CatmullClarkT on the scenes and on
// primitives, the one excluded rule is excluded and no more, and runs that must differ
// (Warren's weights, the boundary rule left in) are caught.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "crosscheck/crosscheck.h"
#include "crosscheck/subdivision_check.h"
#include "fixtures.h"
#include "mesh/errors.h"
#include "mesh/primitives.h"

namespace dgp {
namespace {

std::size_t boundary_vertices(const Mesh& mesh) {
  std::size_t count = 0;
  for (Vertex v : mesh.vertices()) count += v.is_boundary();
  return count;
}

SubdivisionCheckReport check(const Mesh& mesh, SubdivisionScheme scheme, int levels = 1) {
  SubdivisionCheckOptions options;
  options.scheme = scheme;
  options.levels = levels;
  return crosscheck_subdivision(mesh, options);
}

void require_agreement(const SubdivisionCheckReport& report) {
  INFO(report.first_disagreement);
  REQUIRE(report.passed);
  CHECK(report.compared > 0);
  CHECK(report.max_deviation <= 1e-9);
}

TEST_CASE("subdivision: the scenes agree with OpenMesh, one level", "[crosscheck]") {
  for (const test::NamedMesh& named : test::scene_meshes(DGP_SOURCE_DIR "/scenes")) {
    INFO(named.name);
    const Mesh& mesh = named.mesh;
    const std::size_t boundary = boundary_vertices(mesh);
    if (test::is_triangle_mesh(mesh)) {
      const SubdivisionCheckReport loop = check(mesh, SubdivisionScheme::loop);
      require_agreement(loop);
      CHECK(loop.excluded == 0);
      CHECK(loop.faces == 4 * mesh.n_faces());
      CHECK(loop.compared == mesh.n_vertices() + mesh.n_edges());
    }
    const SubdivisionCheckReport catmull_clark = check(mesh, SubdivisionScheme::catmull_clark);
    require_agreement(catmull_clark);
    CHECK(catmull_clark.vertices == mesh.n_vertices() + mesh.n_edges() + mesh.n_faces());
    CHECK(catmull_clark.excluded == boundary);
    CHECK(catmull_clark.compared + catmull_clark.excluded == catmull_clark.vertices);
  }
}

TEST_CASE("subdivision: several levels, polygons, boundaries and high valence agree",
          "[crosscheck]") {
  SECTION("Loop") {
    for (const test::NamedMesh& named : std::vector<test::NamedMesh>{
             {"tetrahedron", tetrahedron()},
             {"icosphere(1)", icosphere(1)},
             {"torus(12, 8) triangulated", triangulated_copy(torus(12, 8)).value()},
             {"grid(5, 4)", grid(5, 4)},
             {"disk(2, 64): valence 64", disk(2, 64)}}) {
      INFO(named.name);
      require_agreement(check(named.mesh, SubdivisionScheme::loop, 3));
    }
  }
  SECTION("Catmull-Clark") {
    for (const test::NamedMesh& named :
         std::vector<test::NamedMesh>{{"cube", cube()},
                                      {"tetrahedron", tetrahedron()},
                                      {"uv_sphere(8, 6): triangles and quads", uv_sphere(8, 6)},
                                      {"cylinder(8, 3): two boundary loops", cylinder(8, 3)},
                                      {"disk(2, 64): valence 64", disk(2, 64)}}) {
      INFO(named.name);
      require_agreement(check(named.mesh, SubdivisionScheme::catmull_clark, 3));
    }
  }
}

TEST_CASE("subdivision: runs that must differ are caught", "[crosscheck]") {
  SECTION("Warren's weights differ from Loop's at valence 5 (an icosphere's old vertices)") {
    SubdivisionCheckOptions options;
    options.loop_weights = LoopWeights::warren;
    const SubdivisionCheckReport report = crosscheck_subdivision(icosphere(1), options);
    CHECK_FALSE(report.passed);
    CHECK_THAT(report.first_disagreement, Catch::Contains("old interior vertex"));
  }
  SECTION("Warren's and Loop's weights coincide at valences 3 and 6") {
    SubdivisionCheckOptions options;
    options.loop_weights = LoopWeights::warren;
    options.levels = 3;  // valence 3 at the old vertices, 6 at every new one
    require_agreement(crosscheck_subdivision(tetrahedron(), options));
  }
  SECTION("the Catmull-Clark boundary rule differs, and only on old boundary vertices") {
    SubdivisionCheckOptions options;
    options.scheme = SubdivisionScheme::catmull_clark;
    options.exclude_boundary_rule = false;
    const SubdivisionCheckReport report = crosscheck_subdivision(grid(4, 3, false), options);
    CHECK_FALSE(report.passed);
    CHECK_THAT(report.first_disagreement, Catch::Contains("old boundary vertex"));
    require_agreement(crosscheck_subdivision(cube(), options));  // closed: nothing to exclude
  }
}

TEST_CASE("subdivision: bad input", "[crosscheck]") {
  CHECK_THROWS_AS(check(cube(), SubdivisionScheme::loop), InvalidInput);
  CHECK_THROWS_AS(check(icosphere(1), SubdivisionScheme::loop, 0), InvalidInput);
  CHECK_THROWS_AS(check(Mesh(), SubdivisionScheme::catmull_clark), InvalidInput);
}

}  // namespace
}  // namespace dgp
