#pragma once
// Assignment A2: subdivision surfaces (handout handouts/A2-subdivision.md).
//
// Each scheme is declared once here, as a function type with its contract and its options
// struct; the student track (student/subdivision.cpp) and the reference implement exactly
// these types (see track.h).
//
// Common rules for every scheme:
// - The scheme changes the mesh only through `ops` (ops.split, ops.flip, ops.move, ...),
//   so every change is a journal step that can be stepped, undone and checked. It
//   announces each phase with ops.phase() and each level with ops.iteration().
// - New positions are computed from the old mesh before any is written, and are written
//   with ops.move() as one step per level: phase "new positions", then
//   ops.step("new positions").
// - Each level starts with ops.iteration(level); the phases are named in each contract.
// - The result is a valid mesh (validate(mesh).ok()).
// - Bad input (an empty mesh, a mesh with an isolated vertex, a mesh the scheme does not
//   take) throws InvalidInput naming the function, before the mesh is changed.

#include "assignment/options.h"
#include "mesh/mesh.h"

namespace dgp {

class Ops;

#define DGP_LINEAR_SUBDIVISION_OPTIONS(X) X(int, levels, 1, 1, 6, "how many times to subdivide")
DGP_OPTIONS(LinearSubdivisionOptions, DGP_LINEAR_SUBDIVISION_OPTIONS)

#define DGP_CATMULL_CLARK_OPTIONS(X) X(int, levels, 1, 1, 6, "how many times to subdivide")
DGP_OPTIONS(CatmullClarkOptions, DGP_CATMULL_CLARK_OPTIONS)

// Warren's weights (u = 3/16 for n = 3, 3/(8n) otherwise) or Loop's original beta.
#define DGP_LOOP_WEIGHTS(X) X(warren) X(loop)
DGP_ENUM(LoopWeights, DGP_LOOP_WEIGHTS)

#define DGP_LOOP_OPTIONS(X)                                                            \
  X(int, levels, 1, 1, 6, "how many times to subdivide")                               \
  X(LoopWeights, weights, LoopWeights::warren, 0, 0, "vertex weights: warren or loop") \
  X(bool, fixed_boundary, false, 0, 0, "keep boundary vertices where they are")
DGP_OPTIONS(LoopOptions, DGP_LOOP_OPTIONS)

// Any polygon mesh becomes a quad mesh: a face point at each face's centroid (the average
// of its corners), an edge point at each edge's midpoint, old vertices unchanged; each face
// of degree n becomes n quads. Phases "insert edge points" (ops.insert_vertex on every
// edge) and "quadrangulate faces" (ops.quadrangulate on every face); no position step.
// Per level: V' = V + E + F, E' = 2E + sum of face degrees, F' = sum of degrees.
// [handout A2 §2]
using LinearSubdivide = void(Ops& ops, const LinearSubdivisionOptions& options);

// Catmull-Clark on any polygon mesh, closed or with boundary; the connectivity and phases
// are those of linear subdivision, then "new positions". Face points at centroids; edge
// points the average of the two endpoints and the two adjacent face points (boundary: the
// midpoint); an interior vertex of valence n moves to (Q + 2R + (n-3)S)/n (Q: average of
// its face points, R: of its edge midpoints, S: the vertex); a boundary vertex to 1/8,
// 3/4, 1/8 of its two boundary neighbours and itself (corners of valence 2 included).
// [handout A2 §3]
using CatmullClarkSubdivide = void(Ops& ops, const CatmullClarkOptions& options);

// Loop on a triangle mesh (anything else is refused with InvalidInput, mesh unchanged).
// Per level, as the notes build it from local operations: phase "split edges" (ops.split on
// every original edge), phase "flip new edges" (ops.flip on every edge a split made from
// its new vertex to an old vertex other than the split edge's ends), then "new positions":
// an edge point is 3/8, 3/8 of its endpoints and 1/8, 1/8 of the two opposite corners
// (boundary: the midpoint); an interior vertex of valence n keeps 1 - n*u of itself
// and u of each neighbour, u = 3/16 for n = 3 and 3/(8n) otherwise (weights=warren), or
// Loop's beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n (weights=loop); a boundary vertex
// goes to 1/8, 3/4, 1/8 (fixed_boundary: it stays, and boundary edge points are midpoints).
// [handout A2 §4]
using LoopSubdivide = void(Ops& ops, const LoopOptions& options);

}  // namespace dgp
