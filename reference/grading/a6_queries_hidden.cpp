// A6's hidden tests: instructor-only, like the rest of reference/. Compiled into the judge
// (dgp_grader) by its name, P_hidden.cpp for part P (src/grader/core.cmake).

#include "grader/parts/a6_queries_catalog.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

using namespace entries;

TestCase hidden(TestCase test) {
  test.visibility = Visibility::Hidden;
  test.timeout_seconds = 20;
  return test;
}

const MeshMaker kNefertiti = fixed([] { return scene("nefertiti.off"); });

// A6x (extra credit, §7): a scan with vertices pushed through it, and lattice pairs.
void add_intersection_hidden_tests(std::vector<TestCase>& tests) {
  TestCase scene_test = hidden(query_test(
      "A6x.self.scene", "self_intersections_naive and _bvh: a scan with 3 vertices pushed through",
      TestKind::Random, 2,
      [](std::uint64_t seed) { return pushed_through(scene("nefertiti.off"), 3, seed); },
      [](const Mesh&, std::uint64_t) {
        return std::vector<QueryItem>{
            {QueryKind::SelfNaive}, {QueryKind::BuildBvh}, {QueryKind::SelfBvh}};
      }));
  scene_test.assignment = "A6x";
  tests.push_back(scene_test);
  TestCase lattice_test =
      hidden(query_test("A6x.triangles.lattice",
                        "triangles_intersect: 500 pairs of triangles of the lattice {0,1,2}^3",
                        TestKind::Boundary, 1, fixed(single_triangle), lattice_pairs(500, 2)));
  lattice_test.assignment = "A6x";
  tests.push_back(lattice_test);
}

}  // namespace

void add_a6_queries_hidden_tests(std::vector<TestCase>& tests) {
  tests.push_back(
      hidden(query_test("A6.mesh.scene", "closest_point_on_mesh: 90 points around a scan",
                        TestKind::Random, 3, kNefertiti, [](const Mesh& mesh, std::uint64_t seed) {
                          return mesh_point_queries(QueryKind::Mesh, mesh, seed, 90);
                        })));
  tests.push_back(hidden(
      query_test("A6.bvh.scene", "build_bvh and closest_point_bvh: 300 points around a scan",
                 TestKind::Random, 4, kNefertiti, [](const Mesh& mesh, std::uint64_t seed) {
                   std::vector<QueryItem> items{{QueryKind::BuildBvh}};
                   for (const QueryItem& q : mesh_point_queries(QueryKind::Bvh, mesh, seed, 300))
                     items.push_back(q);
                   return items;
                 })));
  tests.push_back(hidden(query_test(
      "A6.bvh.structure_grid", "build_bvh: a valid BVH of a jittered triangle grid", TestKind::Easy,
      3, jittered_by_seed([] { return grid(12, 12); }, 0.3),
      [](const Mesh&, std::uint64_t) { return std::vector<QueryItem>{{QueryKind::BuildBvh}}; })));
  add_intersection_hidden_tests(tests);
}

}  // namespace dgp::grader
