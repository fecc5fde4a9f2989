#pragma once
// Mesh comparison up to renumbering: structural isomorphism anchored at one halfedge of
// each mesh, then positions within a tolerance. Used by the tests and the grader's judge,
// so every mismatch is told in words a student understands, naming the element of "your"
// mesh (the first argument) and of "the expected" mesh (the second).
//
// Example:
//   CompareResult r = compare_meshes(yours, yours.halfedge(12), expected, expected.halfedge(40));
//   if (!r.equal) std::cout << r.mismatch << '\n';

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace dgp {

struct CompareOptions {
  double tolerance = 1e-9;        // largest allowed distance between matched vertices
  bool relative = false;          // tolerance times the expected mesh's bounding-box diagonal
  bool compare_positions = true;  // false: connectivity only
};

struct CompareResult {
  bool equal = false;
  std::string mismatch;  // the first mismatch in words; empty when equal
  // The correspondence found, indexed by your mesh's slots: your element -> the expected
  // element (kNoIndex where none). Complete only when `equal`.
  std::vector<Index> vertex_map;
  std::vector<Index> halfedge_map;
  std::vector<Index> face_map;
  std::size_t matched_halfedges = 0;  // how far the walk got (whole mesh when equal)
  double max_distance = 0;            // over matched vertices (when positions were compared)
  double tolerance = 0;               // the absolute tolerance that was applied
  explicit operator bool() const { return equal; }
};

// Walks both meshes in lock-step from the anchors (breadth first over next and twin),
// matching halfedges, vertices and faces, and stops at the first structural mismatch:
// boundary vs interior, a face or boundary loop of another degree, a vertex of another
// degree, an element matched to two, or live elements left unmatched (erased ones are
// ignored, so the meshes may differ in garbage). Then compares matched positions.
// Only the anchors' connected components are walked; anything else counts as unmatched.
// \throw InvalidInput if an anchor is out of range or erased [O(V + H + F)].
CompareResult compare_meshes(const Mesh& yours, Halfedge your_anchor, const Mesh& expected,
                             Halfedge expected_anchor, const CompareOptions& options = {});

// For tests when the expected anchor is unknown: tries compare_meshes from your_anchor
// against every live halfedge of `expected` that could match it (same boundary status,
// face degree and origin degree), and returns the first equal result; when none is equal,
// the attempt that matched most. [O(H) per candidate, O(H^2) worst case]
CompareResult compare_meshes_any_anchor(const Mesh& yours, Halfedge your_anchor,
                                        const Mesh& expected, const CompareOptions& options = {});

// True when both meshes hold the same records bit for bit: slot counts, every halfedge,
// vertex and face record, erased ones included, and every position. What "unchanged"
// means for a refused operation [O(V + H + F)].
bool identical_records(const Mesh& a, const Mesh& b);

}  // namespace dgp
