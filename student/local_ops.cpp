// Assignment A1: local operations. Read handouts/A1-local-operations.md first; the full
// contracts are in src/assignment/local_ops.h. Replace each `throw` with your code (and
// drop [[maybe_unused]] once you use the parameter). Every operation either succeeds and
// leaves a valid mesh, or refuses by returning std::nullopt before changing anything.
#include "assignment/track.h"

namespace dgp::student {

// Rotates e counter-clockwise inside its two faces (triangles (a,b,c), (b,a,d): ab becomes
// cd) and returns e. Refuses boundary edges, c == d, c and d already joined by an edge,
// and (polygons) a face that would repeat a vertex.
std::optional<Edge> flip_edge([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Edge e) {
  throw NotImplemented("flip_edge", "A1 §2");
}

// Inserts a vertex at the midpoint of e, cuts each neighbouring triangle in two, and
// returns the new vertex. Refuses only an edge of a pillow (two triangles, c == d).
std::optional<Vertex> split_edge([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Edge e) {
  throw NotImplemented("split_edge", "A1 §3");
}

// Merges e's endpoints into one vertex at the midpoint and returns it. Refuses when the
// result would not be a valid manifold mesh (link condition, boundary rules; see §4).
std::optional<Vertex> collapse_edge([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Edge e) {
  throw NotImplemented("collapse_edge", "A1 §4");
}

// Fan-triangulates f from the origin of f.halfedge() and returns f (now the triangle
// holding its old halfedge). Refuses when a fan edge already exists.
std::optional<Face> triangulate_face([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Face f) {
  throw NotImplemented("triangulate_face", "A1 §5");
}

// Extra credit: collapses f to one vertex at its centroid and returns it (see §6.1 for
// the refusals).
std::optional<Vertex> collapse_face([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Face f) {
  throw NotImplemented("collapse_face", "A1 §6.1");
}

// Extra credit: removes the interior edge e, merging its two faces into one, which it
// returns. Refuses boundary edges and faces that share another vertex.
std::optional<Face> dissolve_edge([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Edge e) {
  throw NotImplemented("dissolve_edge", "A1 §6.2");
}

// Extra credit: extrudes f (a new ring of vertices joined to the old one by quads) and
// returns f, now on the new ring. Refuses nothing.
std::optional<Face> extrude_face([[maybe_unused]] Mesh& mesh, [[maybe_unused]] Face f) {
  throw NotImplemented("extrude_face", "A1 §6.3");
}

}  // namespace dgp::student
