#pragma once
// Self-intersection of a mesh and intersection of two meshes, through the triangle BVH and
// the exact triangle test (triangle_intersection.h). The definition is CGAL's
// Polygon_mesh_processing::self_intersections': two faces intersect when they share a
// point other than the vertices or the edge they have in common, so that neighbours
// meeting only along their shared edge or at their shared vertex do not count.
//   - Non-triangle faces are fanned from their halfedge's origin (as mesh_triangles); two
//     triangles of the same face are never compared, and a pair of faces is reported once.
//     This is exact for convex faces; a non-convex face is judged by its fan triangles.
//   - Zero-area triangles next to a shared vertex are the segments from it to their other
//     corners, and two zero-area triangles on a shared edge intersect when both pass the
//     same end of it (CGAL instead reports each zero-area face f as the pair (f, f) only).
//   - Bad input: a mesh without faces has no pairs; a non-finite position throws
//     InvalidInput (no answer would be meaningful); a zero-area face is the union of its
//     sides, so it intersects what those segments touch.
//
// Example:
//   for (const FacePair& p : self_intersections(mesh)) std::cout << p.a << ' ' << p.b;

#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp::query {

struct FacePair {
  Index a = kNoIndex, b = kNoIndex;  // a < b for self-intersections; (face of A, face of B)
  glm::dvec3 point{0.0};             // one point of both faces (approximate, finite)
};

// Pairs of faces of `mesh` that intersect anywhere except at the vertices or the edge
// they share (CGAL Polygon_mesh_processing::self_intersections' definition), sorted by (a,b).
// \throw InvalidInput if a position is not finite [O(F log F) typical].
std::vector<FacePair> self_intersections(const Mesh& mesh);
// The same by comparing all pairs of faces, for tests [O(F^2)].
std::vector<FacePair> self_intersections_brute_force(const Mesh& mesh);

// Pairs (face of a, face of b) that intersect (closed faces, nothing excluded), sorted.
// \throw InvalidInput if a position is not finite [O((Fa + Fb) log F) typical].
std::vector<FacePair> intersections(const Mesh& a, const Mesh& b);

}  // namespace dgp::query
