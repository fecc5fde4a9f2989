// A1's hidden and after-due-date tests: instructor-only, like the rest of reference/, so
// neither their definitions nor their data reach the student release. Compiled into the
// judge (dgp_grader) by its name, P_hidden.cpp for part P (src/grader/core.cmake).

#include "grader/parts/a1_local_ops_catalog.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

using namespace entries;
using K = TestKind;

TestCase hidden(TestCase test, Visibility visibility = Visibility::Hidden, double timeout = 10) {
  test.visibility = visibility;
  test.timeout_seconds = timeout;
  return test;
}

const MeshMaker kNefertiti = fixed([] { return scene("nefertiti.off"); });

void add_core(std::vector<TestCase>& tests) {
  tests.push_back(hidden(single(
      "A1.flip.pillow_refused", "A1",
      "flip_edge refuses an edge whose two faces share their third corner", local_op("flip_edge"),
      K::Refusal, 2, fixed(pillow), on_edge(local_op("flip_edge"), any_edge))));
  tests.push_back(
      hidden(sequence("A1.flip.random_scene", "A1", "flip_edge: 500 random flips on a scan",
                      local_op("flip_edge"), 2, kNefertiti, {{local_op("flip_edge"), 1}}, 500)));
  tests.push_back(hidden(
      sequence("A1.split.random_torus_quads", "A1", "split_edge: 200 random splits on a quad torus",
               local_op("split_edge"), 2, jittered_by_seed([] { return torus(8, 6); }),
               {{local_op("split_edge"), 1}}, 200)));
  tests.push_back(
      hidden(sequence("A1.split.random_scene", "A1", "split_edge: 500 random splits on a scan",
                      local_op("split_edge"), 2, kNefertiti, {{local_op("split_edge"), 1}}, 500)));
  tests.push_back(hidden(
      single("A1.collapse.quads", "A1", "collapse_edge: an edge between two quads",
             local_op("collapse_edge"), K::Easy, 2, jittered_by_seed([] { return torus(8, 6); }),
             on_edge(local_op("collapse_edge"), any_edge))));
  tests.push_back(hidden(
      sequence("A1.collapse.random_scene", "A1", "collapse_edge: 300 random collapses on a scan",
               local_op("collapse_edge"), 2, kNefertiti, {{local_op("collapse_edge"), 1}}, 300),
      Visibility::AfterDueDate));
  tests.push_back(hidden(sequence(
      "A1.triangulate.random_scene", "A1", "triangulate_face: 60 random faces of a polygon mesh",
      local_op("triangulate_face"), 1, fixed([] { return scene("double-torus-example.off"); }),
      {{local_op("triangulate_face"), 1}}, 60)));
  tests.push_back(hidden(
      sequence(
          "A1.mixed.random_cow", "A1",
          "flips, splits and collapses: 2000 random operations on the cow",
          local_op("collapse_edge"), 2, fixed([] { return scene("cow.off"); }),
          {{local_op("flip_edge"), 1}, {local_op("split_edge"), 1}, {local_op("collapse_edge"), 1}},
          2000),
      Visibility::AfterDueDate, 20));
  // Cost (issue 10 §4): an operation that scans the whole mesh loses these points. Timed
  // by the judge against the reference (timing.h), so it needs the reference's runner.
  TestCase cost =
      hidden(sequence("A1.cost.random_large_grid", "A1",
                      "flip_edge and split_edge: 2000 random operations on a 45k-face grid, in at "
                      "most 1.5 times the reference's CPU time",
                      local_op("flip_edge"), 4, jittered_by_seed([] { return grid(150, 150); }),
                      {{local_op("flip_edge"), 1}, {local_op("split_edge"), 1}}, 2000),
             Visibility::Hidden, 30);
  local_ops_spec(cost).cost_factor = 1.5;
  tests.push_back(std::move(cost));
}

void add_extra(std::vector<TestCase>& tests) {
  tests.push_back(hidden(sequence(
      "A1x.collapse_face.random_icosphere", "A1x",
      "collapse_face: 30 random faces of a jittered icosphere", local_op("collapse_face"), 1,
      jittered_by_seed([] { return icosphere(2); }), {{local_op("collapse_face"), 1}}, 30)));
  tests.push_back(
      hidden(sequence("A1x.extrude.random_torus", "A1x",
                      "extrude_face: 10 random faces of a quad torus, each ring moved out",
                      local_op("extrude_face"), 1, jittered_by_seed([] { return torus(8, 6); }),
                      {{local_op("extrude_face"), 1}}, 10)));
}

}  // namespace

void add_a1_local_ops_hidden_tests(std::vector<TestCase>& tests) {
  add_core(tests);
  add_extra(tests);
}

}  // namespace dgp::grader
