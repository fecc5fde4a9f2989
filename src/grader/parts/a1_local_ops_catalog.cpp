// A1's visible tests (handout A1). Hidden and after-due-date tests live in
// reference/grading/a1_local_ops_hidden.cpp. A1 (core: flip, split, collapse, triangulate) is worth
// 100 points with its hidden tests; A1x (extra credit: collapse_face, dissolve, extrude) 15.

#include "grader/parts/a1_local_ops_catalog.h"

#include "assignment/track.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

using namespace entries;
using K = TestKind;

const MeshMaker kGrid = jittered_by_seed([] { return grid(4, 4); });
const MeshMaker kQuadGrid = jittered_by_seed([] { return grid(3, 3, false); });
const MeshMaker kIcosphere = jittered_by_seed([] { return icosphere(1); });

void add_flip(std::vector<TestCase>& tests) {
  tests.push_back(single("A1.flip.interior", "A1", "flip_edge: an interior edge of a triangle grid",
                         local_op("flip_edge"), K::Easy, 4, kGrid,
                         on_edge(local_op("flip_edge"), is_interior_edge)));
  tests.push_back(single("A1.flip.near_boundary", "A1",
                         "flip_edge: an interior edge with an endpoint on the boundary",
                         local_op("flip_edge"), K::Boundary, 3, kGrid,
                         on_edge(local_op("flip_edge"), touches_boundary)));
  tests.push_back(single("A1.flip.quads", "A1", "flip_edge: an edge between two quads",
                         local_op("flip_edge"), K::Easy, 2, kQuadGrid,
                         on_edge(local_op("flip_edge"), is_interior_edge)));
  tests.push_back(single("A1.flip.boundary_refused", "A1", "flip_edge refuses a boundary edge",
                         local_op("flip_edge"), K::Refusal, 3, kGrid,
                         on_edge(local_op("flip_edge"), is_boundary_edge)));
  tests.push_back(single("A1.flip.degree3_refused", "A1",
                         "flip_edge refuses an edge of a tetrahedron (c and d already joined)",
                         local_op("flip_edge"), K::Refusal, 3, jittered_by_seed(tetrahedron, 0.1),
                         on_edge(local_op("flip_edge"), any_edge)));
  tests.push_back(single("A1.flip.polygon_refused", "A1",
                         "flip_edge refuses a flip that would put a vertex twice into a face "
                         "(rule 4)",
                         local_op("flip_edge"), K::Refusal, 2,
                         jittered_by_seed(pentagon_and_ear, 0.1),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("flip_edge"), mesh, 0, 1);
                         }));
  tests.push_back(sequence("A1.flip.random_icosphere", "A1",
                           "flip_edge: 300 random flips on a jittered icosphere",
                           local_op("flip_edge"), 3, jittered_by_seed([] { return icosphere(2); }),
                           {{local_op("flip_edge"), 1}}, 300));
}

void add_split(std::vector<TestCase>& tests) {
  tests.push_back(single("A1.split.interior", "A1",
                         "split_edge: an interior edge of a triangle grid", local_op("split_edge"),
                         K::Easy, 3, kGrid, on_edge(local_op("split_edge"), is_interior_edge)));
  tests.push_back(single("A1.split.boundary", "A1", "split_edge: a boundary edge",
                         local_op("split_edge"), K::Boundary, 3, kGrid,
                         on_edge(local_op("split_edge"), is_boundary_edge)));
  tests.push_back(single("A1.split.quads", "A1", "split_edge: an edge between two quads of a cube",
                         local_op("split_edge"), K::Easy, 3, jittered_by_seed(cube, 0.1),
                         on_edge(local_op("split_edge"), any_edge)));
  tests.push_back(
      single("A1.split.triangle_quad", "A1", "split_edge: an edge between a triangle and a quad",
             local_op("split_edge"), K::Easy, 3, jittered_by_seed([] { return uv_sphere(6, 4); }),
             on_edge(local_op("split_edge"), [](Edge e) {
               return e.halfedge().face().degree() != e.halfedge().twin().face().degree();
             })));
  tests.push_back(single("A1.split.pillow_refused", "A1",
                         "split_edge refuses an edge of a pillow (c == d)", local_op("split_edge"),
                         K::Refusal, 2, fixed(pillow), on_edge(local_op("split_edge"), any_edge)));
  tests.push_back(sequence("A1.split.random_disk", "A1",
                           "split_edge: 300 random splits on a jittered disk",
                           local_op("split_edge"), 3, jittered_by_seed([] { return disk(3, 6); }),
                           {{local_op("split_edge"), 1}}, 300));
}

void add_collapse(std::vector<TestCase>& tests) {
  tests.push_back(single("A1.collapse.interior", "A1", "collapse_edge: an interior edge",
                         local_op("collapse_edge"), K::Easy, 3, kGrid,
                         on_edge(local_op("collapse_edge"), is_interior_edge)));
  tests.push_back(single("A1.collapse.boundary", "A1", "collapse_edge: a boundary edge",
                         local_op("collapse_edge"), K::Boundary, 3, kGrid,
                         on_edge(local_op("collapse_edge"), is_boundary_edge)));
  tests.push_back(single("A1.collapse.lone_triangle_refused", "A1",
                         "collapse_edge refuses an edge of a lone triangle (rule 1)",
                         local_op("collapse_edge"), K::Refusal, 2, fixed(single_triangle),
                         on_edge(local_op("collapse_edge"), any_edge)));
  tests.push_back(single("A1.collapse.link_refused", "A1",
                         "collapse_edge refuses an edge failing the link condition (rule 3)",
                         local_op("collapse_edge"), K::Refusal, 2, fixed(starred_icosahedron),
                         [](const Mesh& mesh, std::uint64_t) {
                           const Halfedge h = mesh.face(mesh.n_faces() - 3).halfedge();
                           return operation_between(local_op("collapse_edge"), mesh,
                                                    h.vertex().index(), h.tip().index());
                         }));
  tests.push_back(single("A1.collapse.tetrahedron_refused", "A1",
                         "collapse_edge refuses an edge of a tetrahedron (rule 5)",
                         local_op("collapse_edge"), K::Refusal, 3,
                         jittered_by_seed(tetrahedron, 0.1),
                         on_edge(local_op("collapse_edge"), any_edge)));
  tests.push_back(
      single("A1.collapse.boundary_endpoints_refused", "A1",
             "collapse_edge refuses an interior edge whose ends are on the boundary (rule 4)",
             local_op("collapse_edge"), K::Refusal, 3, jittered_by_seed([] { return grid(3, 1); }),
             on_edge(local_op("collapse_edge"), [](Edge e) { return !e.is_boundary(); })));
  tests.push_back(single("A1.collapse.triangle_quad", "A1",
                         "collapse_edge: an edge between a triangle and a quad of a partly "
                         "triangulated quad grid",
                         local_op("collapse_edge"), K::Easy, 2,
                         jittered_by_seed(partly_triangulated_grid),
                         on_edge(local_op("collapse_edge"), [](Edge e) {
                           return is_interior_edge(e) && e.halfedge().face().degree() !=
                                                             e.halfedge().twin().face().degree();
                         })));
  tests.push_back(single("A1.collapse.cut_pillow_refused", "A1",
                         "collapse_edge refuses an edge whose collapse leaves a pillow, on a quad "
                         "pillow with one quad cut into triangles (rule 5)",
                         local_op("collapse_edge"), K::Refusal, 2, fixed(cut_quad_pillow),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("collapse_edge"), mesh, 0, 1);
                         }));
  tests.push_back(single("A1.collapse.glued_face_refused", "A1",
                         "collapse_edge refuses an edge whose triangle has one face across both "
                         "other edges (rule 6)",
                         local_op("collapse_edge"), K::Refusal, 1, fixed(triangle_inside_pentagon),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("collapse_edge"), mesh, 0, 1);
                         }));
  tests.push_back(single("A1.collapse.face_holds_both_refused", "A1",
                         "collapse_edge refuses an edge whose ends are both corners of another "
                         "face (rule 7)",
                         local_op("collapse_edge"), K::Refusal, 1, fixed(hexagon_with_outer_chord),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("collapse_edge"), mesh, 0, 3);
                         }));
  tests.push_back(sequence(
      "A1.collapse.random_icosphere", "A1",
      "collapse_edge: 150 random collapses on a jittered icosphere", local_op("collapse_edge"), 3,
      jittered_by_seed([] { return icosphere(2); }), {{local_op("collapse_edge"), 1}}, 150));
  tests.push_back(sequence(
      "A1.mixed.random_grid", "A1",
      "flips, splits and collapses: 600 random operations on a jittered grid",
      local_op("collapse_edge"), 2, jittered_by_seed([] { return grid(6, 6); }),
      {{local_op("flip_edge"), 1}, {local_op("split_edge"), 1}, {local_op("collapse_edge"), 1}},
      600));
}

void add_triangulate(std::vector<TestCase>& tests) {
  tests.push_back(single("A1.triangulate.quad", "A1", "triangulate_face: a quad of a cube",
                         local_op("triangulate_face"), K::Easy, 3, jittered_by_seed(cube, 0.1),
                         on_face(local_op("triangulate_face"), any_halfedge)));
  tests.push_back(single("A1.triangulate.hexagon", "A1", "triangulate_face: a hexagon",
                         local_op("triangulate_face"), K::Easy, 3, fixed(hexagon_fan),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("triangulate_face"), mesh, 0, 1);
                         }));
  tests.push_back(single("A1.triangulate.triangle_unchanged", "A1",
                         "triangulate_face returns a triangle unchanged",
                         local_op("triangulate_face"), K::Easy, 2, kIcosphere,
                         on_face(local_op("triangulate_face"), any_halfedge)));
  tests.push_back(single(
      "A1.triangulate.boundary_quad", "A1", "triangulate_face: a quad with an edge on the boundary",
      local_op("triangulate_face"), K::Boundary, 3, kQuadGrid,
      on_face(local_op("triangulate_face"), [](Halfedge h) { return h.twin().is_boundary(); })));
  tests.push_back(single("A1.triangulate.chord_refused", "A1",
                         "triangulate_face refuses when the fan would duplicate an edge",
                         local_op("triangulate_face"), K::Refusal, 3, fixed(quad_with_chord),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("triangulate_face"), mesh, 0, 1);
                         }));
  tests.push_back(sequence(
      "A1.triangulate.random_torus", "A1",
      "triangulate_face: 40 random faces of a jittered quad torus", local_op("triangulate_face"), 3,
      jittered_by_seed([] { return torus(8, 6); }), {{local_op("triangulate_face"), 1}}, 40));
}

void add_extra(std::vector<TestCase>& tests) {
  tests.push_back(single("A1x.collapse_face.interior", "A1x",
                         "collapse_face: a triangle of an icosphere", local_op("collapse_face"),
                         K::Easy, 1, kIcosphere, on_face(local_op("collapse_face"), any_halfedge)));
  tests.push_back(single(
      "A1x.collapse_face.boundary_refused", "A1x",
      "collapse_face refuses a face with a corner on the boundary", local_op("collapse_face"),
      K::Refusal, 1, kGrid,
      on_face(local_op("collapse_face"), [](Halfedge h) { return h.twin().is_boundary(); })));
  tests.push_back(single("A1x.collapse_face.quad", "A1x", "collapse_face: a quad of a torus",
                         local_op("collapse_face"), K::Easy, 1,
                         jittered_by_seed([] { return torus(8, 6); }),
                         on_face(local_op("collapse_face"), any_halfedge)));
  tests.push_back(single("A1x.collapse_face.octahedron", "A1x",
                         "collapse_face: a face of an octahedron (the merged vertex keeps exactly "
                         "3 neighbours)",
                         local_op("collapse_face"), K::Boundary, 1,
                         jittered_by_seed(octahedron, 0.1),
                         on_face(local_op("collapse_face"), any_halfedge)));
  tests.push_back(single("A1x.collapse_face.shared_edges_refused", "A1x",
                         "collapse_face refuses a face that shares two edges with one neighbour",
                         local_op("collapse_face"), K::Refusal, 1,
                         jittered_by_seed(quad_grid_with_degree2_vertex, 0.1),
                         on_face(local_op("collapse_face"), [](Halfedge h) {
                           for (Vertex v : h.face().vertices())
                             if (v.is_boundary()) return false;
                           return h.face().degree() == 5;
                         })));
  tests.push_back(single("A1x.dissolve.interior", "A1x", "dissolve_edge: an interior edge",
                         local_op("dissolve_edge"), K::Easy, 1, kIcosphere,
                         on_edge(local_op("dissolve_edge"), any_edge)));
  tests.push_back(single("A1x.dissolve.boundary_refused", "A1x",
                         "dissolve_edge refuses a boundary edge", local_op("dissolve_edge"),
                         K::Refusal, 1, kGrid,
                         on_edge(local_op("dissolve_edge"), is_boundary_edge)));
  tests.push_back(
      single("A1x.dissolve.degree2_refused", "A1x",
             "dissolve_edge refuses an edge at a vertex of degree 2", local_op("dissolve_edge"),
             K::Refusal, 1, jittered_by_seed(quad_grid_with_degree2_vertex, 0.1),
             on_edge(local_op("dissolve_edge"), [](Edge e) {
               return !e.is_boundary() && (e.v0().degree() == 2 || e.v1().degree() == 2);
             })));
  tests.push_back(single("A1x.dissolve.shared_corner_refused", "A1x",
                         "dissolve_edge refuses an edge whose two faces share another corner",
                         local_op("dissolve_edge"), K::Refusal, 1, fixed(faces_sharing_a_corner),
                         [](const Mesh& mesh, std::uint64_t) {
                           return operation_between(local_op("dissolve_edge"), mesh, 0, 1);
                         }));
  tests.push_back(sequence(
      "A1x.dissolve.random_grid", "A1x", "dissolve_edge: 30 random dissolves on a jittered grid",
      local_op("dissolve_edge"), 1, jittered_by_seed([] { return grid(5, 5); }),
      {{local_op("dissolve_edge"), 1}}, 30));
  tests.push_back(single("A1x.extrude.triangle", "A1x", "extrude_face: a triangle of an icosphere",
                         local_op("extrude_face"), K::Easy, 1, kIcosphere,
                         on_face(local_op("extrude_face"), any_halfedge)));
  tests.push_back(single(
      "A1x.extrude.boundary_quad", "A1x", "extrude_face: a quad with an edge on the boundary",
      local_op("extrude_face"), K::Boundary, 2, kQuadGrid,
      on_face(local_op("extrude_face"), [](Halfedge h) { return h.twin().is_boundary(); })));
}

}  // namespace

void add_a1_local_ops_tests(std::vector<TestCase>& tests) {
  add_flip(tests);
  add_split(tests);
  add_collapse(tests);
  add_triangulate(tests);
  add_extra(tests);
}

}  // namespace dgp::grader
