#pragma once
// Assignment A6: closest-point and ray queries (handout handouts/A6-closest-point.md).
//
// Each function is declared once here, as a function type with its contract; the student
// track (student/queries.cpp, namespace dgp::student) and the reference track implement
// exactly these types (see track.h).
//
// Common rules:
// - Positions are glm::dvec3; a coordinate that is NaN or infinite is bad input: throw
//   dgp::InvalidInput naming the function.
// - Degenerate triangles (zero area: collinear or repeated corners, or a single point) are
//   valid input: a degenerate triangle is the union of its three sides. "Zero area" is
//   relative, so it depends on neither scale nor position: |ab x ac| <= 1e-14 |longest
//   side|^2 (the framework's threshold; a triangle far from it either way is judged
//   strictly). A ray never hits a zero-area triangle, and no answer is ever NaN.
// - Mesh queries require a mesh with at least one face, every face a triangle; otherwise
//   throw InvalidInput. Ties between faces may be broken either way: the grader compares
//   distances, and checks that the point lies on the face returned.
// - The grader's tolerance: points and distances within 1e-9 of the bounding-box diagonal.

#include <compare>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp {

// A closest point: where it is, how far from the query point, and (mesh queries) the face
// holding it.
struct ClosestPoint {
  glm::dvec3 point{0.0};
  double distance = 0;    // |p - point|
  Index face = kNoIndex;  // mesh queries: a face containing point; kNoIndex for one triangle
};

// A ray hit: origin + t * direction = (1 - u - v) a + u b + v c.
struct TriangleHit {
  double t = 0;
  double u = 0, v = 0;
};

// One node of the BVH students build (§4). A leaf holds faces[first, first + count); an
// inner node has count == 0 and two children, nodes[left] and nodes[right]. Every box holds
// every corner of every triangle below it.
struct BvhNode {
  glm::dvec3 box_min{0.0}, box_max{0.0};
  Index left = kNoIndex, right = kNoIndex;  // inner nodes only
  Index first = 0, count = 0;               // leaves only (count >= 1)
};

// A BVH over a mesh's faces: nodes[0] is the root, and `faces` lists every face index of
// the mesh exactly once, grouped by leaf.
struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<Index> faces;
};

// The point of triangle (a, b, c) closest to p, and its distance (face = kNoIndex). On the
// triangle's inside, an edge or a corner as the case may be; exact when p lies on the
// triangle. \throw InvalidInput for a non-finite coordinate [O(1)]. [handout A6 §2]
using ClosestPointOnTriangle = ClosestPoint(const glm::dvec3& p, const glm::dvec3& a,
                                            const glm::dvec3& b, const glm::dvec3& c);

// The point of the mesh closest to p, its distance and its face, by trying every face.
// \throw InvalidInput for a non-finite p, a mesh without faces or a non-triangle face
// [O(F)]. [handout A6 §3]
using ClosestPointOnMesh = ClosestPoint(const Mesh& mesh, const glm::dvec3& p);

// A BVH over the faces of a triangle mesh (§4: leaves of at most 8 faces, split at the
// median of the face centroids along the axis they spread most). The grader accepts any
// valid tree: each face in exactly one leaf, leaves of 1 to 8 faces, every box holding its
// triangles' corners and its children's boxes; the split rule is what makes it fast
// (graded by timing). \throw InvalidInput for a mesh without faces or a non-triangle face
// [O(F log F)]. [handout A6 §4]
using BuildBvh = Bvh(const Mesh& mesh);

// The same answer as closest_point_on_mesh (equal distance), found through `bvh` (built by
// build_bvh for this mesh) by skipping every box farther than the best distance so far.
// \throw InvalidInput for a non-finite p, a mesh without faces, an empty BVH, or a visited
// face that is not a triangle (checking every face would cost O(F)) [O(log F) typical].
// [handout A6 §5]
using ClosestPointBvh = ClosestPoint(const Mesh& mesh, const Bvh& bvh, const glm::dvec3& p);

// Möller–Trumbore: where the ray origin + t * direction, t >= 0, meets triangle (a, b, c)
// (edges and corners included, and t = 0: a ray starting on the triangle hits it at its
// origin; either side), or nullopt when it misses, is parallel to the triangle's plane or
// the triangle has zero area. \throw InvalidInput for a non-finite coordinate or
// a zero direction [O(1)]. [handout A6 §6]
using RayTriangleIntersect = std::optional<TriangleHit>(const glm::dvec3& origin,
                                                        const glm::dvec3& direction,
                                                        const glm::dvec3& a, const glm::dvec3& b,
                                                        const glm::dvec3& c);

// A pair of faces that intersect (§7), smaller index first.
struct FacePair {
  Index a = kNoIndex, b = kNoIndex;  // a < b
  auto operator<=>(const FacePair&) const = default;
};

// Extra credit (§7). Whether the closed triangles (p0, p1, p2) and (q0, q1, q2) share at
// least one point: touching at a corner or along a side counts, and so does one lying
// inside the other in a common plane. A zero-area triangle is the union of its sides (a
// point when its corners coincide). Judged against the framework's exact test; every
// decision should be the sign of an orientation determinant (a sliver is a triangle, not
// its sides). \throw InvalidInput for a non-finite coordinate [O(1)]. [handout A6 §7.1]
using TrianglesIntersect = bool(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                const glm::dvec3& q0, const glm::dvec3& q1, const glm::dvec3& q2);

// Every pair of faces of the triangle mesh that intersect anywhere except at the vertices
// or the edge they share (CGAL's self_intersections definition): faces sharing an edge
// intersect when they are folded flat onto each other (coplanar, on the same side of the
// edge); faces sharing one vertex intersect when the side opposite that vertex of one meets
// the other. Each pair once, a < b, sorted; by trying every pair of faces. \throw
// InvalidInput for a mesh without faces, a non-triangle face or a non-finite position
// [O(F^2)]. [handout A6 §7.2]
using SelfIntersectionsNaive = std::vector<FacePair>(const Mesh& mesh);

// self_intersections_naive's answer through `bvh` (built by build_bvh for this mesh), by
// comparing only faces in overlapping boxes. \throw as self_intersections_naive, and for an
// empty BVH [O(F log F + pairs) typical]. [handout A6 §7.3]
using SelfIntersectionsBvh = std::vector<FacePair>(const Mesh& mesh, const Bvh& bvh);

}  // namespace dgp
