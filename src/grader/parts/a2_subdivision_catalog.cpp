// A2's visible tests (handout A2 §7): each scheme on closed meshes, meshes with boundary,
// vertices of valence 3 and 12 or more, polygons (linear and Catmull-Clark) and varied
// options. Judged by judge_subdivision() against the reference's result; hidden tests in
// reference/grading/a2_subdivision_hidden.cpp. Loop builds on the student's split and flip:
// every Loop test that carries points runs on the reference's (prerequisite independence,
// handout A2 §7), so a wrong A1 operation costs A1's points only.

#include <cmath>
#include <numbers>

#include "grader/catalog_helpers.h"
#include "grader/parts/a2_subdivision.h"
#include "mesh/builder.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"

namespace dgp::grader {

namespace entries {

TestCase subdivision_test(std::string id, std::string title, TestKind kind, double points,
                          std::string_view scheme, std::vector<std::string> settings,
                          MeshMaker mesh) {
  TestCase test;
  test.part = kSubdivisionPart;
  test.spec = SubdivisionSpec{&assignment_function(scheme), std::move(settings)};
  test.id = std::move(id);
  test.assignment = "A2";
  test.title = std::move(title);
  test.kind = kind;
  test.points = points;
  test.make_mesh = std::move(mesh);
  if (scheme == "loop_subdivide" && points > 0) test.local_ops_track = "reference";
  return test;
}

Mesh bipyramid(int n) {
  PolygonSoup soup;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    soup.positions.push_back({std::cos(a), std::sin(a), 0.1 * (k % 2)});
  }
  soup.positions.push_back({0, 0, 1.3});
  soup.positions.push_back({0, 0, -0.9});
  const Index top = Index(n), bottom = Index(n + 1);
  for (int k = 0; k < n; ++k) {
    const Index a = Index(k), b = Index((k + 1) % n);
    soup.add_face({a, b, top});
    soup.add_face({b, a, bottom});
  }
  return build_mesh(soup).mesh;
}

Mesh prism(int n) {
  PolygonSoup soup;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * k / n;
      soup.positions.push_back({std::cos(a), (1 + 0.2 * z) * std::sin(a), 1.5 * z});
    }
  std::vector<Index> bottom, top;
  for (int k = 0; k < n; ++k) {
    bottom.push_back(Index(n - 1 - k));
    top.push_back(Index(n + k));
    const Index a = Index(k), b = Index((k + 1) % n);
    soup.add_face({a, b, Index(n + b), Index(n + a)});
  }
  soup.add_face(bottom);
  soup.add_face(top);
  return build_mesh(soup).mesh;
}

}  // namespace entries

namespace {

using namespace entries;
using K = TestKind;

constexpr std::string_view kLinear = "linear_subdivide";
constexpr std::string_view kCatmullClark = "catmull_clark_subdivide";
constexpr std::string_view kLoop = "loop_subdivide";

}  // namespace

void add_a2_subdivision_tests(std::vector<TestCase>& tests) {
  tests.push_back(subdivision_test("A2.linear.cube", "linear_subdivide: a cube (closed, quads)",
                                   K::Easy, 2, kLinear, {}, fixed(cube)));
  tests.push_back(
      subdivision_test("A2.linear.polygons_boundary",
                       "linear_subdivide: a hexagon surrounded by triangles (polygons, boundary)",
                       K::Boundary, 2, kLinear, {}, jittered_by_seed(hexagon_fan)));
  tests.push_back(subdivision_test(
      "A2.linear.high_valence", "linear_subdivide: a fan of 12 triangles (a vertex of valence 12)",
      K::Boundary, 2, kLinear, {}, jittered_by_seed([] { return disk(1, 12); }, 0.1)));
  tests.push_back(subdivision_test("A2.linear.two_levels",
                                   "linear_subdivide levels=2: a pentagonal prism", K::Easy, 2,
                                   kLinear, {"levels=2"}, fixed([] { return prism(5); })));
  tests.push_back(subdivision_test("A2.catmull_clark.cube",
                                   "catmull_clark_subdivide: a cube (closed, valence 3)", K::Easy,
                                   3, kCatmullClark, {}, fixed(cube)));
  tests.push_back(
      subdivision_test("A2.catmull_clark.polygons",
                       "catmull_clark_subdivide: a hexagonal prism (hexagons and quads, closed)",
                       K::Easy, 3, kCatmullClark, {}, jittered_by_seed([] { return prism(6); })));
  tests.push_back(subdivision_test(
      "A2.catmull_clark.boundary",
      "catmull_clark_subdivide: a quad grid (boundary, corners of valence 2)", K::Boundary, 3,
      kCatmullClark, {}, jittered_by_seed([] { return grid(3, 3, false); })));
  tests.push_back(subdivision_test(
      "A2.catmull_clark.polygons_boundary",
      "catmull_clark_subdivide: a hexagon surrounded by triangles (polygons, boundary)",
      K::Boundary, 3, kCatmullClark, {}, jittered_by_seed(hexagon_fan)));
  tests.push_back(
      subdivision_test("A2.catmull_clark.high_valence",
                       "catmull_clark_subdivide: a UV sphere whose poles have valence 14", K::Easy,
                       3, kCatmullClark, {}, fixed([] { return uv_sphere(14, 5); })));
  tests.push_back(subdivision_test("A2.catmull_clark.two_levels",
                                   "catmull_clark_subdivide levels=2: a tetrahedron", K::Easy, 3,
                                   kCatmullClark, {"levels=2"}, fixed(tetrahedron)));
  tests.push_back(subdivision_test("A2.loop.tetrahedron",
                                   "loop_subdivide: a tetrahedron (closed, valence 3)", K::Easy, 3,
                                   kLoop, {}, fixed(tetrahedron)));
  tests.push_back(subdivision_test("A2.loop.icosphere", "loop_subdivide: a jittered icosphere",
                                   K::Easy, 3, kLoop, {},
                                   jittered_by_seed([] { return icosphere(1); })));
  tests.push_back(subdivision_test("A2.loop.boundary",
                                   "loop_subdivide: a triangulated disk (boundary)", K::Boundary, 3,
                                   kLoop, {}, jittered_by_seed([] { return disk(2, 8); })));
  tests.push_back(subdivision_test("A2.loop.high_valence",
                                   "loop_subdivide: a bipyramid whose poles have valence 13",
                                   K::Easy, 3, kLoop, {}, fixed([] { return bipyramid(13); })));
  tests.push_back(subdivision_test(
      "A2.loop.high_valence_boundary",
      "loop_subdivide: a fan of 12 triangles (interior valence 12, boundary)", K::Boundary, 3,
      kLoop, {}, jittered_by_seed([] { return disk(1, 12); }, 0.1)));
  tests.push_back(subdivision_test(
      "A2.loop.weights_loop", "loop_subdivide weights=loop: a jittered icosphere", K::Easy, 3,
      kLoop, {"weights=loop"}, jittered_by_seed([] { return icosphere(1); })));
  tests.push_back(subdivision_test(
      "A2.loop.fixed_boundary", "loop_subdivide fixed_boundary=true: a triangulated disk",
      K::Boundary, 3, kLoop, {"fixed_boundary=true"}, jittered_by_seed([] { return disk(2, 8); })));
  tests.push_back(subdivision_test("A2.loop.two_levels", "loop_subdivide levels=2: a bipyramid",
                                   K::Easy, 3, kLoop, {"levels=2"},
                                   fixed([] { return bipyramid(5); })));
  // The one Loop on the student's own split and flip: it shows both working together, and
  // carries no points, so that a wrong split or flip is not charged to A2.
  tests.push_back(subdivision_test(
      "A2.loop.own_split_flip",
      "loop_subdivide on your own split_edge and flip_edge: a jittered icosphere (informational)",
      K::Easy, 0, kLoop, {}, jittered_by_seed([] { return icosphere(1); })));
}

}  // namespace dgp::grader
