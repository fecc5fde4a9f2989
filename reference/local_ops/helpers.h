#pragma once
// Helpers shared by the reference local operations (instructor-only, like all of reference/).

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp::reference::detail {

// Throws InvalidHandle naming `function` unless x is a live element of `mesh` [O(1)].
template <class H>
void require_live(const Mesh& mesh, H x, const char* function) {
  if (x.is_null())
    throw InvalidHandle(std::string(function) + ": called with a null " + kind_name(H::kind));
  if (x.mesh() != &mesh)
    throw InvalidHandle(std::string(function) + ": " + to_string(x) + " belongs to another mesh");
  mesh.check(x, H::kind, function);
}

// The halfedge from a to b, or a null halfedge when they are not neighbours [O(deg a)].
Halfedge find_halfedge(Vertex a, Vertex b);

// Whether a and b (neither isolated) share an edge [O(min(deg a, deg b))]: the two fans are
// walked together, so the cost is the smaller one and their memory reads overlap.
bool are_neighbors(Vertex a, Vertex b);

// Whether the face of h (null: h is on the boundary) is a triangle [O(1)].
bool is_triangle_side(Halfedge h);

// Whether the face of h has corner v [O(degree of the face)].
bool face_has_corner(Halfedge h, Vertex v);

// Puts `by` where `old` is in its loop (face cycle or boundary loop): by takes old's
// neighbours in the loop and its face, and becomes the face's halfedge if old was [O(1)].
void replace_in_loop(Halfedge old, Halfedge by);

// Removes a triangle next to a collapsing edge by gluing its two other edges, once the
// collapsing edge's ends are merged (so keep and drop.twin() start at the same vertex):
// keep takes the place of drop's twin, and the vertices whose halfedge was drop or its
// twin move to keep's edge. The caller then erases drop's edge and the face [O(1)].
void glue_triangle_edges(Halfedge keep, Halfedge drop);

// Makes v.halfedge() an outgoing boundary halfedge when v has one; v.halfedge() must be a
// live outgoing halfedge on entry [O(deg v)].
void adjust_outgoing(Vertex v);

// Neighbour indices of v, sorted, in a per-thread buffer reused by the next call.
const std::vector<Index>& sorted_neighbors(Vertex v);

// Corner indices of the face of h, sorted, in a per-thread buffer reused by the next call.
const std::vector<Index>& sorted_corners(Halfedge h);

bool contains(const std::vector<Index>& sorted, Index i);

}  // namespace dgp::reference::detail
