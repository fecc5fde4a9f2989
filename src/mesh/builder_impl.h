#pragma once
// Private to the builder (builder.cpp, builder_checks.cpp): the scratch topology that the
// soup checks compute and that build_mesh emits the mesh from. Everything is flat arrays
// indexed by soup vertex or by soup corner (position in PolygonSoup::corners), so the
// whole analysis is linear in the soup size, whatever the vertex valences.

#include <cstddef>
#include <span>
#include <vector>

#include "mesh/big_array.h"
#include "mesh/builder.h"

namespace dgp::build {

// Values of Topology::mate besides a corner index.
inline constexpr Index kUnpaired = kNoIndex;  // the corner's edge has no opposite corner
inline constexpr Index kCut = kErased;        // the corner is on a bad edge (already reported)
inline bool is_corner(Index mate) { return mate < kCut; }

// A problem before its message is written: messages are only formatted for the listed ones.
// a and b by kind: out of range (corner position, bad index), repeated vertex (the two
// corner positions), too few (degree), non-manifold edge (first corner on the edge, the one
// that made it non-manifold), inconsistent orientation (earlier corner, later corner),
// complex vertex (number of fans, first corner of the first fan).
struct RawProblem {
  BuildProblemKind kind;
  Index face = kNoIndex;
  Index vertex = kNoIndex;
  Index a = kNoIndex;
  Index b = kNoIndex;
};

// Memory the stages hand on to each other. A fresh large allocation costs a page fault per
// 4 KiB on first touch, which dominates a million-face build, so each stage reuses arrays
// an earlier one touched: corners holds the edge buckets, then the fan walk's marks, then
// build_mesh's halfedge ids; vertices hold the edge and fan tallies, then boundary links.
struct Scratch {
  detail::UnsetArray<Index> corners;
  std::vector<Index> vertices[4];
};

// The soup face holding corner c, kNoIndex for kNoIndex [O(log F)].
Index face_of(const PolygonSoup& soup, Index c);

struct Topology {
  const PolygonSoup* soup = nullptr;
  std::size_t n_vertices = 0;
  std::size_t n_faces = 0;
  bool is_triangles = false;      // the soup's face offsets were freed: face f is corners 3f..3f+2
  std::vector<char> vertex_used;  // per vertex: named by an in-range corner of some face
  std::vector<char> vertex_unchecked;  // per vertex: next to a rejected face or a bad edge
  // Per corner, allocated unset and written in full by the analysis.
  detail::UnsetArray<Index> succ;  // the next corner of its face; kNoIndex if rejected
  detail::UnsetArray<Index> mate;  // the corner traversing its edge backwards, or k*
  Scratch scratch;
  std::vector<RawProblem> problems;

  Index origin(Index c) const { return soup->corners[c]; }
  Index target(Index c) const { return soup->corners[succ[c]]; }
  Index face_begin(Index f) const { return is_triangles ? 3 * f : Index(soup->face_begin[f]); }
  std::span<const Index> face(Index f) const {
    return is_triangles ? std::span<const Index>(soup->corners.data() + 3 * f, 3) : soup->face(f);
  }
  Index face_of(Index c) const {
    return is_triangles && c != kNoIndex ? c / 3 : build::face_of(*soup, c);
  }
};

// Throws InvalidInput (naming `caller`) when face_begin is not a valid partition of the
// corners, or the soup is too large for 32-bit indices: a broken container, not a broken
// surface, so it is not a BuildProblem [O(F)].
void check_structure(const PolygonSoup& soup, const char* caller);

// Runs every check (faces, edges, fans, positions) and fills the topology [O(V + C)].
// `owned` is the soup when the caller gave it up: if all its faces are triangles, its face
// offsets are freed after the structure check (8 bytes a face at the peak), and
// restore_face_offsets gives them back.
// \throw InvalidInput from check_structure.
Topology analyse(const PolygonSoup& soup, const BuildOptions& options, const char* caller,
                 PolygonSoup* owned = nullptr);

// Refills an owned triangle soup's face offsets that analyse freed.
void restore_face_offsets(const Topology& topology, PolygonSoup& owned);

// The listed problems, sorted by face then vertex, with their messages (at most `cap`).
std::vector<BuildProblem> format_problems(const Topology& topology, std::size_t cap);

}  // namespace dgp::build
