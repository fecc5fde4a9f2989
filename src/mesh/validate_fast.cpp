// The fast path of validate(): one pass over the halfedges, one over the faces and one over
// the vertices, answering only "would validate() find nothing?". It leans on what the
// halfedge pass establishes for the whole mesh, so each later step reads little:
//  - every live h has a live next n with prev(n) == h. Then next is injective on the
//    finite set of live halfedges, so a bijection, and prev is its inverse: next-prev holds
//    both ways and every next-cycle closes.
//  - n starts where h ends, h is no self-loop, n lies in h's face (or on the boundary with
//    h), and no cycle has length 1 or 2 (n != h, next(n) != h). So face cycles and boundary
//    loops close with one face each, and the rotation twin().next() around v permutes the
//    halfedges leaving v: a fan walk closes without checks.
// Counting the halfedges of each face and from each vertex then proves coverage: a face is
// one cycle when its cycle is as long as its count (for a triangle, count 3 is enough, as
// cycles have at least 3 halfedges); a vertex is one fan when its fan is. Any doubt returns
// false, and validate() runs the full, explaining check.
#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/validate_detail.h"

namespace dgp::detail {
namespace {

class FastCheck {
 public:
  FastCheck(const Mesh& mesh, const ValidateOptions& options)
      : mesh_(mesh),
        options_(options),
        n_halfedges_(mesh.halfedge_slots()),
        n_vertices_(mesh.vertex_slots()),
        n_faces_(mesh.face_slots()),
        outgoing_(n_vertices_, 0),
        face_size_(n_faces_, 0) {}

  bool run() { return halfedges() && faces() && vertices(); }

 private:
  const HalfedgeRecord& record(Index h) const { return mesh_.halfedge_record(h); }
  bool halfedges();
  bool faces();
  bool is_simple_cycle(Index f, Index start);
  bool vertices();
  bool is_single_fan(Index v, Index start);
  bool are_distinct();
  bool are_distinct_sorted();

  const Mesh& mesh_;
  const ValidateOptions& options_;
  std::size_t n_halfedges_, n_vertices_, n_faces_;
  std::vector<Index> outgoing_;   // live halfedges starting at each vertex
  std::vector<Index> face_size_;  // live halfedges naming each face
  std::vector<Index> scratch_;    // vertices of a polygon, tips of a fan
};

bool FastCheck::halfedges() {
  for (Index h = 0; h < n_halfedges_; ++h) {
    const HalfedgeRecord& r = record(h);
    if (r.vertex == kErased) continue;  // a live twin of it fails below
    const HalfedgeRecord& t = record(h ^ 1);
    if (t.vertex == kErased || r.next >= n_halfedges_ || r.prev >= n_halfedges_ ||
        r.vertex >= n_vertices_ || t.vertex == r.vertex || r.next == h)
      return false;
    const HalfedgeRecord& n = record(r.next);  // live: it starts at t.vertex, not kErased
    if (n.vertex != t.vertex || n.prev != h || n.face != r.face || n.next == h) return false;
    if (r.face == kNoIndex) {
      if (r.next == (h ^ 1)) return false;  // an edge without faces
    } else {
      if (r.face >= n_faces_) return false;
      ++face_size_[r.face];
    }
    ++outgoing_[r.vertex];  // an erased vertex with outgoing halfedges fails in vertices()
  }
  return true;
}

bool FastCheck::faces() {
  for (Index f = 0; f < n_faces_; ++f) {
    const Index h = mesh_.face_halfedge(f);
    if (h == kErased) {
      if (face_size_[f] != 0) return false;  // named by a live halfedge
      continue;
    }
    if (h >= n_halfedges_ || record(h).vertex == kErased || record(h).face != f) return false;
    if (face_size_[f] != 3 && !is_simple_cycle(f, h)) return false;
  }
  return true;
}

// The cycle from start covers all face_size_[f] halfedges of f and repeats no vertex.
bool FastCheck::is_simple_cycle(Index f, Index start) {
  scratch_.clear();
  Index h = start;
  do {
    if (scratch_.size() == face_size_[f]) return false;
    scratch_.push_back(record(h).vertex);
    h = record(h).next;
  } while (h != start);
  return scratch_.size() == face_size_[f] && are_distinct();
}

bool FastCheck::vertices() {
  for (Index v = 0; v < n_vertices_; ++v) {
    const Index h = mesh_.vertex_halfedge(v);
    if (h == kErased) {
      if (outgoing_[v] != 0) return false;
      continue;
    }
    const glm::dvec3& p = mesh_.vertex_position(v);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    if (h == kNoIndex) {
      if (outgoing_[v] != 0 || !options_.allow_isolated_vertices) return false;
      continue;
    }
    if (h >= n_halfedges_ || record(h).vertex != v || !is_single_fan(v, h)) return false;
  }
  return true;
}

// The fan from start reaches all outgoing_[v] halfedges, has at most one boundary gap (and
// then starts at it) and distinct tips (no duplicate edge).
bool FastCheck::is_single_fan(Index v, Index start) {
  scratch_.clear();
  int gaps = 0;
  Index h = start;
  do {
    if (scratch_.size() == outgoing_[v]) return false;
    const HalfedgeRecord& t = record(h ^ 1);
    scratch_.push_back(t.vertex);
    gaps += record(h).face == kNoIndex;
    h = t.next;
  } while (h != start);
  if (scratch_.size() != outgoing_[v]) return false;
  if (gaps > 1 || (gaps == 1 && record(start).face != kNoIndex)) return false;
  return are_distinct();
}

// Pairwise for the usual small fans and faces, by sorting otherwise.
inline bool FastCheck::are_distinct() {
  const std::size_t n = scratch_.size();
  if (n > 16) return are_distinct_sorted();
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (scratch_[i] == scratch_[j]) return false;
  return true;
}

bool FastCheck::are_distinct_sorted() {
  std::sort(scratch_.begin(), scratch_.end());
  return std::adjacent_find(scratch_.begin(), scratch_.end()) == scratch_.end();
}

}  // namespace

bool is_valid_fast(const Mesh& mesh, const ValidateOptions& options) {
  return FastCheck(mesh, options).run();
}

}  // namespace dgp::detail
