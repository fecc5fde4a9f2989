#pragma once
// The reference's subdivision schemes against OpenMesh's uniform subdividers (DESIGN.md,
// "Cross-check with OpenMesh"; issue 12, Part 2.5). Needs dgp_reference linked into the
// program, like crosscheck.h.
//
// What is compared, level by level:
//   loop_subdivide (weights=loop)  vs OpenMesh::Subdivider::Uniform::LoopT on a TriMesh
//   catmull_clark_subdivide        vs OpenMesh::Subdivider::Uniform::CatmullClarkT on a PolyMesh
// Matching, by structure: an old vertex is matched to its copy (both sides append new
// vertices after the old ones, which the face comparison would catch otherwise); a new
// vertex to the OpenMesh vertex born from the same old edge (its two old neighbours) or,
// for a Catmull-Clark face point (no old neighbour), the same old face (the old vertices
// two steps away), never by index or position (see origin_of in subdivision_check.cpp).
// Then the counts, the faces and the positions (within 1e-9 of the level's input
// bounding-box diagonal) must agree. Before the next level OpenMesh's positions are set
// to ours, so that an excluded rule's difference does not spread. OpenMesh runs with
// double points and normals (LoopT sums through vector_cast<Normal>: float normals would
// round Loop's positions to float, about 1e-9 of the diagonal).
//
// Where the two differ (read from OpenMesh 9's LoopT.hh and CatmullClarkT_impl.hh):
// - Catmull-Clark, boundary vertex [excluded]: ours 1/8, 3/4, 1/8 of its two boundary
//   neighbours and itself; OpenMesh's update_vertex takes the mean of the vertex and its
//   two boundary edge midpoints, i.e. 1/6, 2/3, 1/6. Old boundary vertices' positions are
//   not compared (counted in `excluded`); their edge points (midpoints) and everything
//   else are.
// - Loop: no boundary rule differs (both: boundary edge point the midpoint, boundary
//   vertex 1/8, 3/4, 1/8). OpenMesh has neither Warren's weights nor fixed_boundary, so
//   the reference runs with weights=loop and fixed_boundary=false. OpenMesh's table of
//   Loop weights holds valences below 50 by default and is indexed unchecked; the check
//   sizes it to the mesh's largest valence first.

#include <cstddef>
#include <string>

#include "assignment/subdivision.h"
#include "mesh/mesh.h"

namespace dgp {

enum class SubdivisionScheme { loop, catmull_clark };

struct SubdivisionCheckOptions {
  SubdivisionScheme scheme = SubdivisionScheme::loop;
  int levels = 1;
  // The reference's Loop weights. Only `loop` is OpenMesh's; `warren` must disagree at
  // any valence other than 3 and 6 (the tests use it to show the check can fail).
  LoopWeights loop_weights = LoopWeights::loop;
  // Excludes the Catmull-Clark boundary vertex rule; false must disagree on a mesh with
  // boundary (the tests use it to show the exclusion is needed, and no wider).
  bool exclude_boundary_rule = true;
};

struct SubdivisionCheckReport {
  bool passed = true;
  std::size_t vertices = 0, edges = 0, faces = 0;  // ours, after the last level compared
  std::size_t compared = 0;                        // vertex positions compared, over all levels
  std::size_t excluded = 0;        // positions not compared because of an excluded rule
  double max_deviation = 0;        // largest distance compared, relative to the diagonal
  std::string first_disagreement;  // empty when passed

  // Self-intersecting face pairs (query::self_intersections) of the input and of ours after
  // the last level: an input without any that gains some fails the check.
  std::size_t self_intersections_before = 0, self_intersections_after = 0;
};

// The name of the rule `exclude_boundary_rule` leaves out, for reports.
inline constexpr const char* kCatmullClarkBoundaryRule =
    "Catmull-Clark boundary vertex (ours 1/8, 3/4, 1/8; OpenMesh 1/6, 2/3, 1/6)";

// Subdivides copies of `mesh` in the reference and in OpenMesh, `options.levels` times,
// and compares them after each level. Stops at the first disagreement.
// \throw InvalidInput for levels < 1, or what the reference throws on bad input (a
// non-triangle mesh for Loop, an empty mesh, an isolated vertex), or when the new
// vertices cannot be matched because two old faces have the same vertex set
// [O(levels * (V + H log H)) per level's mesh].
SubdivisionCheckReport crosscheck_subdivision(const Mesh& mesh,
                                              const SubdivisionCheckOptions& options);

}  // namespace dgp
