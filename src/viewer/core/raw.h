#pragma once
// Bounded walks over a mesh's raw records. The viewer must draw and inspect a mesh that a
// student's operation broke, where handle navigation could throw or never end, so every
// walk here checks indices and stops after a cap.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp::viewer {

inline constexpr std::size_t kMaxWalk = 1024;  // longest face cycle or vertex fan walked

// True when h is a halfedge slot whose edge is not erased.
bool live_halfedge(const Mesh& mesh, Index h);
// The halfedges of f's next-cycle into `out` (cleared first); false when f is erased, the
// cycle is broken or longer than kMaxWalk (out then holds what was walked) [O(degree)].
bool face_cycle(const Mesh& mesh, Index f, std::vector<Index>& out);
// The outgoing halfedges of v by twin().next() into `out`; false like face_cycle.
bool vertex_fan(const Mesh& mesh, Index v, std::vector<Index>& out);
// Number of outgoing halfedges, 0 for a broken fan or an isolated vertex [O(degree)].
int vertex_valence(const Mesh& mesh, Index v);
// Newell normal of f scaled by twice its area, zero when the cycle is broken [O(degree)].
glm::dvec3 face_area_normal(const Mesh& mesh, Index f);
// Unit area-weighted normal at v, zero when degenerate or broken [O(degree^2)].
glm::dvec3 vertex_normal(const Mesh& mesh, Index v);
// The tip (twin's origin) of h, kNoIndex when out of range.
Index halfedge_tip(const Mesh& mesh, Index h);

}  // namespace dgp::viewer
