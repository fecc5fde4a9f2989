#pragma once
// Assignment A1: local operations (handout handouts/A1-local-operations.md).
//
// Each operation is declared once here, as a function type with its contract. The student
// track (student/local_ops.cpp, namespace dgp::student) and the reference track
// (namespace dgp::reference) both implement exactly these types; track.h builds the table
// of each side from the same list, so a signature cannot differ between the two sides.
//
// Common rules for every operation:
// - A refusal returns std::nullopt and leaves the mesh unchanged, bit for bit (same
//   records, same slot counts, nothing erased, nothing allocated).
// - Elements are erased with mesh.erase() and never reused; call garbage_collection()
//   later. Handles to elements that were not erased stay valid.
// - The mesh is valid before and after (validate(mesh).ok()).
// - Positions: new vertices go where the contract says; no other position changes.

#include <optional>

#include "mesh/mesh.h"

namespace dgp {

// Rotates e counter-clockwise inside the union of its two faces: each endpoint moves one
// corner forward along its face, so for triangles (a,b,c) and (b,a,d) the edge ab becomes
// cd. Works for faces of any degree; counts unchanged. Returns the same edge e.
// Refuses: boundary edges; a flip whose new endpoints are already joined by an edge (it
// would duplicate it); in a triangle mesh, a flip that would leave an endpoint with
// degree < 3; faces so small that the endpoints would not change (a degree-2 corner).
// [handout A1 §2]
using FlipEdge = std::optional<Edge>(Mesh& mesh, Edge e);

// Inserts a new vertex at the midpoint of e and returns it; its halfedge() lies along the
// split edge (points to one of the two former endpoints). Interior edge between two
// triangles: 2 faces become 4 (V+1, E+3, F+2). Boundary edge of a triangle: 1 becomes 2
// (V+1, E+2, F+1), the new vertex is a boundary vertex. Faces that are not triangles are
// bisected without new edges: they gain a corner (V+1, E+1, F+0 for that side).
// Refuses nothing on a valid mesh. [handout A1 §3]
using SplitEdge = std::optional<Vertex>(Mesh& mesh, Edge e);

// Merges the endpoints of e into one vertex at the midpoint and returns it. Triangle mesh,
// interior edge: removes 1 vertex, 3 edges and 2 faces (V-1, E-3, F-2); boundary edge:
// V-1, E-2, F-1. A polygon next to e loses one corner instead of vanishing.
// Refuses: when the link condition fails (the endpoints share a neighbour that is not
// the third corner of a triangle containing e), when it would close a tetrahedron or
// collapse a lone triangle (the result would have fewer than 4 vertices in a closed
// component or fewer than 3 in an open one), and when it would join two boundary vertices
// through an interior edge. [handout A1 §4]
using CollapseEdge = std::optional<Vertex>(Mesh& mesh, Edge e);

// Fan-triangulates f from its halfedge's origin: a face of degree n becomes n-2 triangles
// (E+(n-3), F+(n-3)). Returns f (now the triangle holding f's original halfedge). A
// triangle is returned unchanged. Refuses nothing. [handout A1 §5]
using TriangulateFace = std::optional<Face>(Mesh& mesh, Face f);

// Extra credit. Collapses face f to a single vertex at its centroid, which it returns;
// refuses when the result would not be a valid manifold mesh (as collapse_edge would for
// any of its edges) or f touches the boundary. [handout A1 §6.1]
using CollapseFace = std::optional<Vertex>(Mesh& mesh, Face f);

// Extra credit. Removes the interior edge e and merges its two faces into one, which it
// returns (E-1, F-1). Refuses boundary edges and edges whose two faces are the same face
// or whose removal would leave a vertex of degree 1. [handout A1 §6.2]
using DissolveEdge = std::optional<Face>(Mesh& mesh, Edge e);

// Extra credit. Extrudes f: a copy of f is inserted, joined to the old ring by a band of
// quads, and returned; new vertices start at the old positions (the caller moves them).
// A face of degree n adds n vertices, 2n edges and n faces. Refuses nothing.
// [handout A1 §6.3]
using ExtrudeFace = std::optional<Face>(Mesh& mesh, Face f);

}  // namespace dgp
