// A2's hidden tests: instructor-only, like the rest of reference/. Compiled into the judge
// (dgp_grader) by its name, P_hidden.cpp for part P (src/grader/core.cmake).

#include "grader/catalog_helpers.h"
#include "grader/parts/a2_subdivision.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

using namespace entries;
using K = TestKind;

TestCase hidden(TestCase test) {
  test.visibility = Visibility::Hidden;
  test.timeout_seconds = 20;
  return test;
}

}  // namespace

void add_a2_subdivision_hidden_tests(std::vector<TestCase>& tests) {
  tests.push_back(hidden(subdivision_test(
      "A2.linear.hidden_torus", "linear_subdivide levels=2: a jittered quad torus", K::Random, 2,
      "linear_subdivide", {"levels=2"}, jittered_by_seed([] { return torus(8, 6); }))));
  tests.push_back(hidden(subdivision_test(
      "A2.catmull_clark.hidden_triangles",
      "catmull_clark_subdivide levels=2: a jittered icosphere (triangles to quads)", K::Random, 3,
      "catmull_clark_subdivide", {"levels=2"}, jittered_by_seed([] { return icosphere(1); }))));
  tests.push_back(hidden(subdivision_test(
      "A2.catmull_clark.hidden_cylinder",
      "catmull_clark_subdivide: an open cylinder (two boundary loops)", K::Random, 2,
      "catmull_clark_subdivide", {}, jittered_by_seed([] { return cylinder(12, 3); }))));
  tests.push_back(hidden(subdivision_test(
      "A2.loop.hidden_disk", "loop_subdivide levels=2 weights=loop: a jittered disk", K::Random, 3,
      "loop_subdivide", {"levels=2", "weights=loop"},
      jittered_by_seed([] { return disk(3, 7); }))));
  tests.push_back(hidden(subdivision_test(
      "A2.loop.hidden_grid", "loop_subdivide levels=2 fixed_boundary=true: a triangle grid",
      K::Random, 3, "loop_subdivide", {"levels=2", "fixed_boundary=true"},
      jittered_by_seed([] { return grid(5, 4); }))));
  tests.push_back(hidden(subdivision_test(
      "A2.loop.hidden_high_valence", "loop_subdivide: a bipyramid whose poles have valence 17",
      K::Random, 2, "loop_subdivide", {}, jittered_by_seed([] { return bipyramid(17); }, 0.1))));
}

}  // namespace dgp::grader
