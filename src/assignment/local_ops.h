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
//   records, same slot counts, nothing erased, nothing allocated): decide, then write.
// - Elements are erased with mesh.erase() and never reused; call garbage_collection()
//   later. Handles to elements that were not erased stay valid.
// - The mesh is valid before and after (validate(mesh).ok()); in particular a boundary
//   vertex keeps an outgoing boundary halfedge as its halfedge(), and no two edges join
//   the same two vertices.
// - Positions: new vertices go where the contract says; no other position changes.
// - Cost: proportional to the degrees of the elements involved, never to the mesh size.
// - A null, erased or other-mesh handle is bad input: the reference throws InvalidHandle.
// Where a contract says "the reference keeps ...", that is the reference's choice of
// which records survive; the grader compares meshes up to renumbering, so any choice works.
//
// Refusal rules marked [OpenMesh] are those of OpenMesh's TriConnectivity::is_flip_ok and
// is_collapse_ok; on triangle meshes the two refuse exactly the same operations except
// where a rule is marked [ours]. In the contracts, h = e.halfedge() runs from a = e.v0()
// to b = e.v1(), and t = h.twin().

#include <optional>

#include "mesh/mesh.h"

namespace dgp {

// Rotates e counter-clockwise inside the union of its two faces: each endpoint moves one
// corner forward along its face (h's tip becomes c = h.next().tip(), t's tip becomes
// d = t.next().tip()), so for triangles (a,b,c) and (b,a,d) the edge ab becomes cd with h
// running d->c. Works for faces of any degree; counts and face degrees unchanged. Returns e.
// Refuses: (1) a boundary edge [OpenMesh]; (2) c == d [OpenMesh]; (3) c and d already
// joined by an edge [OpenMesh] (this covers an interior endpoint of degree 3 in a triangle
// mesh); (4) [ours, polygons only] a new face that would visit a vertex twice (d already a
// corner of h's face, or c of t's face; with triangles this is rule 2). [handout A1 §2]
using FlipEdge = std::optional<Edge>(Mesh& mesh, Edge e);

// Inserts a new vertex m at the midpoint of e and returns it; m.halfedge() lies along the
// split edge (points to a or b), and is the boundary halfedge when e was on the boundary.
// Each triangle next to e is cut in two by a new edge from m to its opposite corner; a
// face of higher degree just gains the corner m. Interior edge between two triangles:
// V+1, E+3, F+2; boundary edge of a triangle: V+1, E+2, F+1; a non-triangle side adds no
// edge or face (two quads: V+1, E+1, F+0). Refuses only (1) [ours] an edge whose two faces
// are triangles with the same third corner (c == d, a pillow): both cuts would join m to c,
// a duplicate edge. The reference
// keeps h (now m->b), adds the edge a-m, and each cut face keeps the half holding h or t.
// [handout A1 §3]
using SplitEdge = std::optional<Vertex>(Mesh& mesh, Edge e);

// Merges a and b into one vertex at their midpoint and returns it (the reference keeps
// b's record). A triangle next to e disappears and its two other edges become one; a
// polygon next to e loses one corner. Triangle mesh, interior edge: V-1, E-3, F-2;
// boundary edge: V-1, E-2, F-1; each polygon side removes one edge and one face fewer.
// Refuses: (1) a triangle next to e whose two other edges are both boundary edges (a
// lone triangle) [OpenMesh]; (2) two triangles next to e with the same third corner
// [OpenMesh]; (3) the link condition: a and b share a neighbour that is not the third
// corner of a triangle next to e [OpenMesh]; (4) a and b both on the boundary while e is
// interior [OpenMesh]; (5) [ours] a collapse that would leave a pillow: a closed part of
// the mesh with at most two faces (two faces glued along all their edges). Each vanishing
// triangle takes one face with it, so this is e lying in a closed part of at most
// 2 + (number of triangles next to e) faces: in a triangle mesh exactly any edge of a
// tetrahedron (OpenMesh allows it and returns the pillow); also any edge of a quad pillow,
// or a quad-and-triangle edge of a quad pillow whose other quad is cut into two triangles.
// Polygons only, never firing on triangle meshes: (6) the two faces across a
// vanishing triangle's other edges are one face (OpenMesh's PolyConnectivity rule);
// (7) [ours] a face not next to e holds both a and b (it would visit the merged vertex
// twice; this covers (6), whose one face holds a and b). [handout A1 §4]
using CollapseEdge = std::optional<Vertex>(Mesh& mesh, Edge e);

// Fan-triangulates f from the origin v of f.halfedge(): a face of degree n becomes n-2
// triangles that all hold v (E+(n-3), F+(n-3)). Returns f, now the triangle that holds
// f's original halfedge. A triangle is returned unchanged. Refuses [ours, polygons only]
// when v is already joined by an edge to a corner of f other than its two neighbours in f
// (the fan would duplicate that edge). [handout A1 §5]
using TriangulateFace = std::optional<Face>(Mesh& mesh, Face f);

// Extra credit. Collapses face f of degree n to one vertex at the centroid of its corners,
// which it returns (the reference keeps the origin of f.halfedge()). Each neighbouring
// triangle across an edge of f disappears (its two other edges become one); a polygon
// neighbour loses one corner. Counts: V-(n-1), E-n, F-1, and one more edge and face per
// neighbouring triangle. Refuses when f has a corner on the boundary; when two corners
// that are not neighbours in f are joined by an edge; when f shares more than one edge
// with a neighbouring face; when a vertex outside f is a neighbour of several corners,
// unless they are just the two ends of one edge of f and it is the third corner of the
// triangle across that edge; when a face other than f and its edge neighbours holds two
// corners; and when the merged vertex would have fewer than 3 neighbours.
// [handout A1 §6.1]
using CollapseFace = std::optional<Vertex>(Mesh& mesh, Face f);

// Extra credit. Removes the interior edge e and merges its two faces into one, which it
// returns (E-1, F-1; the reference keeps h's face). Refuses a boundary edge, and an edge
// whose two faces share a vertex besides a and b (the merged face would visit it twice;
// this includes an endpoint of degree 2, which would be left with degree 1).
// [handout A1 §6.2]
using DissolveEdge = std::optional<Face>(Mesh& mesh, Edge e);

// Extra credit. Extrudes f: n new vertices, copies of f's corners at the same positions
// (the caller moves them), form a new ring joined to the old one by n quads; f itself
// moves onto the new ring and is returned, and each old edge of f now bounds one quad.
// A face of degree n adds n vertices, 2n edges and n faces. Refuses nothing.
// [handout A1 §6.3]
using ExtrudeFace = std::optional<Face>(Mesh& mesh, Face f);

}  // namespace dgp
