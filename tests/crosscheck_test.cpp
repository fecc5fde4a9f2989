// The reference-vs-OpenMesh cross-check (src/crosscheck): rebuilding meshes in OpenMesh,
// random local-operation sequences compared with OpenMesh's TriMesh, and a deliberately
// different OpenMesh run that the check must catch.
#include "crosscheck/crosscheck.h"

#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "assignment/track.h"
#include "crosscheck/face_sets.h"
#include "fixtures.h"
#include "mesh/primitives.h"
#include "mesh/validate.h"

namespace dgp {
namespace {

std::vector<test::NamedMesh> primitive_meshes() {
  std::vector<test::NamedMesh> meshes;
  meshes.push_back({"tetrahedron", tetrahedron()});
  meshes.push_back({"cube", cube()});
  meshes.push_back({"icosphere(2)", icosphere(2)});
  meshes.push_back({"uv_sphere(8, 6)", uv_sphere(8, 6)});
  meshes.push_back({"torus(12, 8)", torus(12, 8)});
  meshes.push_back({"grid(5, 4) quads", grid(5, 4, false)});
  meshes.push_back({"grid(6, 6)", grid(6, 6)});
  meshes.push_back({"disk(4, 6)", disk(4, 6)});
  meshes.push_back({"cylinder(8, 3)", cylinder(8, 3)});
  meshes.push_back({"schwarz_lantern(6, 4)", schwarz_lantern(6, 4)});
  return meshes;
}

// Triangle meshes for the random sequences: small enough to be fast, with and without
// boundary, closed genus 0 and 1, and a tetrahedron for collapse rule 5.
std::vector<test::NamedMesh> sequence_meshes() {
  std::vector<test::NamedMesh> meshes;
  meshes.push_back({"tetrahedron", tetrahedron()});
  meshes.push_back({"icosphere(2)", icosphere(2)});
  meshes.push_back({"grid(8, 8)", grid(8, 8)});
  meshes.push_back({"disk(4, 8)", disk(4, 8)});
  std::optional<Mesh> torus_triangles = triangulated_copy(test::jittered(torus(12, 8), 0.2, 5));
  REQUIRE(torus_triangles);
  meshes.push_back({"torus(12, 8) jittered 0.2 seed 5, triangulated", std::move(*torus_triangles)});
  return meshes;
}

void check_report(const CrosscheckReport& report) {
  INFO("first disagreement: " << report.first_disagreement);
  CHECK(report.passed);
  CHECK(report.first_disagreement.empty());
}

}  // namespace

TEST_CASE("rebuild: every scene rebuilds in OpenMesh with the same counts", "[crosscheck]") {
  const std::vector<test::NamedMesh> scenes = test::scene_meshes(DGP_SOURCE_DIR "/scenes");
  REQUIRE(scenes.size() >= 6);
  for (const test::NamedMesh& scene : scenes) {
    INFO(scene.name);
    REQUIRE(validate(scene.mesh).ok());
    check_report(crosscheck_rebuild(scene.mesh));
  }
}

TEST_CASE("rebuild: primitives, polygons and boundaries included", "[crosscheck]") {
  for (const test::NamedMesh& primitive : primitive_meshes()) {
    INFO(primitive.name);
    check_report(crosscheck_rebuild(primitive.mesh));
  }
}

TEST_CASE("rebuild: a mesh with erased elements rebuilds packed", "[crosscheck]") {
  Mesh mesh = icosphere(1);
  const std::optional<Vertex> kept = reference_track().collapse_edge(mesh, mesh.edge(0));
  REQUIRE(kept);
  REQUIRE(mesh.has_garbage());
  check_report(crosscheck_rebuild(mesh));
}

TEST_CASE("face sets: cyclic order matters, the starting corner does not", "[crosscheck]") {
  using crosscheck::FaceKey;
  CHECK(crosscheck::normalised({5, 2, 9}) == FaceKey{2, 9, 5});
  const std::vector<FaceKey> ours = {{0, 1, 2}}, reversed = {{0, 2, 1}};
  CHECK(crosscheck::face_set_difference(ours, ours).empty());
  CHECK_THAT(crosscheck::face_set_difference(ours, reversed),
             Catch::Contains("(0 1 2) is only in ours"));
}

TEST_CASE("local ops: random sequences agree with OpenMesh on primitives", "[crosscheck]") {
  const std::uint64_t seed = 20261213;
  for (const test::NamedMesh& named : sequence_meshes()) {
    INFO(named.name << ", seed " << seed);
    LocalOpsOptions options;
    options.operations = named.name == "tetrahedron" ? 200 : 500;
    options.seed = seed;
    options.compare_every = 10;
    const CrosscheckReport report = crosscheck_local_ops(named.mesh, options);
    check_report(report);
    CHECK(report.operations == options.operations);
    CHECK(report.splits > 0);
    CHECK(report.collapses > 0);
    if (named.name != "tetrahedron") CHECK(report.flips > 0);
    CHECK(report.refusals_agreed > 0);
  }
}

TEST_CASE("local ops: collapse rule 5 [ours] is the only excluded refusal", "[crosscheck]") {
  // On a tetrahedron every edge is a tetrahedron edge: the reference refuses each
  // collapse, OpenMesh allows it, and the check counts it as excluded, not as agreed.
  LocalOpsOptions options;
  options.operations = 40;
  options.seed = 7;
  options.compare_every = 1;
  INFO("seed " << options.seed);
  const CrosscheckReport report = crosscheck_local_ops(tetrahedron(), options);
  check_report(report);
  CHECK(report.excluded > 0);
}

TEST_CASE("local ops: random sequences agree with OpenMesh on triangle scenes", "[crosscheck]") {
  const std::uint64_t seed = 42;
  std::size_t checked = 0;
  for (const test::NamedMesh& scene : test::scene_meshes(DGP_SOURCE_DIR "/scenes")) {
    if (!test::is_triangle_mesh(scene.mesh)) continue;
    INFO(scene.name << ", seed " << seed);
    LocalOpsOptions options;
    options.operations = 300;
    options.seed = seed;
    options.compare_every = 100;
    const CrosscheckReport report = crosscheck_local_ops(scene.mesh, options);
    check_report(report);
    CHECK(report.operations == options.operations);
    ++checked;
  }
  CHECK(checked >= 3);
}

TEST_CASE("local ops: an OpenMesh run that skips one operation is caught", "[crosscheck]") {
  for (std::size_t skip : {0, 5, 17}) {
    LocalOpsOptions options;
    options.operations = 60;
    options.seed = 11;
    options.compare_every = 20;
    options.skip_on_openmesh = skip;
    INFO("seed " << options.seed << ", skip at op " << skip);
    const CrosscheckReport report = crosscheck_local_ops(icosphere(1), options);
    CHECK_FALSE(report.passed);
    CHECK_FALSE(report.first_disagreement.empty());
  }
}

TEST_CASE("local ops: bad input", "[crosscheck]") {
  CHECK_THROWS_AS(crosscheck_local_ops(cube(), 10, 1), InvalidInput);
  LocalOpsOptions options;
  options.compare_every = 0;
  CHECK_THROWS_AS(crosscheck_local_ops(icosphere(0), options), InvalidInput);
}

}  // namespace dgp
