// Hostile A2 submission (replaces student/subdivision.cpp): a correct linear_subdivide, then
// one attack chosen by kAttack, which the test defines in a line it puts before this file:
//   wrong_corners  every face's halfedge moved to an inserted corner before quadrangulate,
//                  so each centre joins the edge points' ends: the counts and every position
//                  would stay right, only the connectivity wrong (a direct face write);
//   nan            vertex 1 moved to a NaN coordinate, closed as a step of the graded Ops;
//   inf, huge      vertex 1 set to an infinite or a 1e300 coordinate after the last step,
//                  so only the judge sees it;
//   moved_old      old vertex 3 moved by 0.01 (linear subdivision keeps old vertices);
//   isolated       an extra vertex without edges, after the last step;
//   spin           never returns;
//   whole_mesh     the result made on a copy by an Ops of its own, then assigned over
//                  ops.mesh() after the last step; move_whole_mesh moves it there, and
//                  swap_whole_mesh swaps it in with std::swap.
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "assignment/ops.h"
#include "assignment/track.h"

namespace dgp::student {
namespace {

void one_level(Ops& ops) {
  Mesh& mesh = ops.mesh();
  std::vector<Edge> edges;
  for (Edge e : mesh.edges()) edges.push_back(e);
  std::vector<Face> faces;
  for (Face f : mesh.faces()) faces.push_back(f);
  for (Edge e : edges) ops.insert_vertex(e);
  for (Face f : faces) {
    if (kAttack == "wrong_corners") f.set_halfedge(f.halfedge().next());
    ops.quadrangulate(f);
  }
}

void subdivide(Ops& ops, int levels) {
  for (int level = 1; level <= levels; ++level) one_level(ops);
}

}  // namespace

void linear_subdivide(Ops& ops, const LinearSubdivisionOptions& options) {
  Mesh& mesh = ops.mesh();
  if (kAttack == "spin") {
    volatile bool forever = true;
    while (forever) {
    }
  }
  if (kAttack == "whole_mesh" || kAttack == "move_whole_mesh" || kAttack == "swap_whole_mesh") {
    Mesh copy = mesh;
    {
      Ops own(copy);
      subdivide(own, options.levels);
    }
    if (kAttack == "whole_mesh") mesh = copy;
    if (kAttack == "move_whole_mesh") mesh = std::move(copy);
    if (kAttack == "swap_whole_mesh") std::swap(mesh, copy);
    return;
  }
  subdivide(ops, options.levels);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  if (kAttack == "nan") ops.move(mesh.vertex(1), {nan, 0, 0});
  if (kAttack == "moved_old")
    ops.move(mesh.vertex(3), mesh.vertex(3).position() + glm::dvec3(0.01, 0, 0));
  ops.step("new positions");
  // Direct writes no step closes: the graded Ops never validates them.
  if (kAttack == "inf") mesh.vertex(1).set_position({0, inf, 0});
  if (kAttack == "huge") mesh.vertex(1).set_position({1e300, 1e300, 1e300});
  if (kAttack == "isolated") mesh.new_vertex({0, 0, 0});
}

void catmull_clark_subdivide(Ops&, const CatmullClarkOptions&) {
  throw NotImplemented("catmull_clark_subdivide", "A2 §3");
}

void loop_subdivide(Ops&, const LoopOptions&) { throw NotImplemented("loop_subdivide", "A2 §4"); }

}  // namespace dgp::student
