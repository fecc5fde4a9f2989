// The builder's analysis of a soup: per-face checks, edge grouping, fan counting around
// vertices and positions. Everything is linear in the soup size: edges are grouped by a
// counting sort on their smaller vertex, so a vertex of huge valence costs no more than
// many small ones, and no std::map or per-face allocation is involved.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "mesh/big_array.h"
#include "mesh/builder_impl.h"

namespace dgp::build {
namespace {

// Largest corner count whose halfedges (at most two per corner) fit below kErased.
constexpr std::size_t kMaxCorners = 0x7ffffffeu;

// Positions i < j of a vertex repeated in `face`, or {kNoIndex, kNoIndex}. Small faces are
// compared pairwise; large ones use `stamp` (per vertex: last face seen) to stay linear.
std::pair<Index, Index> find_repeat(std::span<const Index> face, Index f, std::size_t n_vertices,
                                    std::vector<Index>& stamp) {
  const Index d = Index(face.size());
  if (d <= 8) {
    for (Index j = 1; j < d; ++j)
      for (Index i = 0; i < j; ++i)
        if (face[i] == face[j]) return {i, j};
    return {kNoIndex, kNoIndex};
  }
  if (stamp.empty()) stamp.assign(n_vertices, kNoIndex);
  for (Index j = 0; j < d; ++j) {
    if (stamp[face[j]] != f) {
      stamp[face[j]] = f;
      continue;
    }
    const Index i = Index(std::find(face.begin(), face.end(), face[j]) - face.begin());
    return {i, j};
  }
  return {kNoIndex, kNoIndex};
}

// Index range, degree and repeated vertices of face f. A face that passes gets its corners
// linked by succ; one that fails is left out of the edge and fan analysis, and so are fan
// problems at its vertices (removing a face can split a fan that was fine).
void check_face(Topology& t, Index f, std::vector<Index>& stamp) {
  const std::span<const Index> face = t.face(f);
  const Index begin = t.face_begin(f), d = Index(face.size());
  bool is_in_range = true;
  for (Index k = 0; k < d; ++k) {
    if (face[k] < t.n_vertices) {
      t.vertex_used[face[k]] = 1;
      continue;
    }
    t.problems.push_back({BuildProblemKind::IndexOutOfRange, f, kNoIndex, k, face[k]});
    is_in_range = false;
  }
  bool is_ok = is_in_range && d >= 3;
  if (d < 3) t.problems.push_back({BuildProblemKind::TooFewVertices, f, kNoIndex, d});
  if (is_in_range) {
    const auto [i, j] = find_repeat(face, f, t.n_vertices, stamp);
    if (i != kNoIndex) {
      t.problems.push_back({BuildProblemKind::RepeatedVertex, f, face[i], i, j});
      is_ok = false;
    }
  }
  if (!is_ok) {
    for (Index v : face)
      if (v < t.n_vertices) t.vertex_unchecked[v] = 1;
    for (Index k = 0; k < d; ++k) t.succ[begin + k] = t.mate[begin + k] = kNoIndex;
    return;
  }
  for (Index k = 0; k < d; ++k) t.succ[begin + k] = begin + (k + 1 == d ? 0 : k + 1);
}

// The end of corner c's edge that is not `lo`.
Index other_end(const Topology& t, Index c, Index lo) {
  const Index from = t.origin(c);
  return from == lo ? t.target(c) : from;
}

// Per larger end `hi` of the edges in the bucket of smaller end `lo`, valid while
// owner[hi] == lo: the first two corners along (lo, hi); second is kNoIndex while there is
// one corner, and first becomes kCut once a third arrives.
struct EdgeTally {
  EdgeTally(Scratch& s, std::size_t n)
      : owner(s.vertices[0]), first(s.vertices[1]), second(s.vertices[2]) {
    detail::assign_huge(owner, n, kNoIndex);
    detail::assign_huge(first, n, Index(0));
    detail::assign_huge(second, n, Index(0));
  }
  std::vector<Index>& owner;
  std::vector<Index>& first;
  std::vector<Index>& second;
};

// Marks both ends of a bad edge, so that no fan problem is reported next to it.
void flag_edge(Topology& t, Index c) {
  t.vertex_unchecked[t.origin(c)] = t.vertex_unchecked[t.target(c)] = 1;
}

// First pass over one bucket: tallies the corners per edge. A third corner on an edge makes
// it non-manifold, reported here, at the face that made it so.
void tally_bucket(Topology& t, std::span<const Index> bucket, Index lo, EdgeTally& e) {
  for (Index c : bucket) {
    const Index hi = other_end(t, c, lo);
    if (e.owner[hi] != lo) {
      e.owner[hi] = lo;
      e.first[hi] = c;
      e.second[hi] = kNoIndex;
    } else if (e.second[hi] == kNoIndex) {
      e.second[hi] = c;
    } else if (e.first[hi] != kCut) {
      t.problems.push_back(
          {BuildProblemKind::NonManifoldEdge, t.face_of(c), t.origin(c), e.first[hi], c});
      flag_edge(t, c);
      e.first[hi] = kCut;
    }
  }
}

// Second pass: one corner is a boundary edge (mate stays kUnpaired), two opposite corners
// are twins; the corners of any other edge are cut (treated as boundary) once reported.
void pair_bucket(Topology& t, std::span<const Index> bucket, Index lo, const EdgeTally& e) {
  for (Index c : bucket) {
    const Index hi = other_end(t, c, lo), first = e.first[hi], second = e.second[hi];
    if (second == kNoIndex) {
      t.mate[c] = kUnpaired;
      continue;
    }
    if (first != kCut && t.origin(first) != t.origin(second)) {
      t.mate[c] = c == first ? second : first;
      continue;
    }
    t.mate[c] = kCut;
    if (first == kCut || c == first) continue;
    t.problems.push_back(
        {BuildProblemKind::InconsistentOrientation, t.face_of(c), t.origin(c), first, c});
    flag_edge(t, c);
  }
}

// Groups the corners of accepted faces by undirected edge with a counting sort on the
// smaller vertex into scratch.corners, then tallies and pairs each bucket. Fills mate.
void group_edges(Topology& t) {
  const Index nv = Index(t.n_vertices), nc = Index(t.succ.size());
  std::vector<Index>& start = t.scratch.vertices[3];
  detail::assign_huge(start, std::size_t(nv) + 1, Index(0));
  for (Index c = 0; c < nc; ++c)
    if (t.succ[c] != kNoIndex) ++start[std::min(t.origin(c), t.target(c)) + 1];
  for (Index v = 0; v < nv; ++v) start[v + 1] += start[v];
  detail::UnsetArray<Index>& bucket = t.scratch.corners;
  detail::reserve_huge(bucket, start[nv]);
  bucket.resize(start[nv]);
  for (Index c = 0; c < nc; ++c)
    if (t.succ[c] != kNoIndex) bucket[start[std::min(t.origin(c), t.target(c))]++] = c;

  EdgeTally tally(t.scratch, nv);
  Index begin = 0;
  for (Index lo = 0; lo < nv; ++lo) {
    const Index end = start[lo];  // the fill loop moved start[lo] to the bucket's end
    const std::span<const Index> corners(bucket.data() + begin, end - begin);
    tally_bucket(t, corners, lo, tally);
    pair_bucket(t, corners, lo, tally);
    begin = end;
  }
}

// Walks one fan around a vertex from its outgoing corner `start`, rotating to the corner
// after the mate, until the fan closes or meets a boundary (or cut) edge. Marks the corners
// and returns the smallest, whose face is the fan's first face.
Index walk_fan(const Topology& t, Index start, detail::UnsetArray<Index>& visited) {
  Index smallest = kNoIndex;
  for (Index c = start; !visited[c];) {
    visited[c] = 1;
    smallest = std::min(smallest, c);
    const Index m = t.mate[c];
    if (!is_corner(m)) break;
    c = t.succ[m];
  }
  return smallest;
}

// Per vertex: the number of fans and the first corners of its two earliest fans.
struct FanTally {
  explicit FanTally(Scratch& s, std::size_t n)
      : fans(s.vertices[0]), first(s.vertices[1]), second(s.vertices[2]) {
    detail::assign_huge(fans, n, Index(0));
    detail::assign_huge(first, n, kNoIndex);
    detail::assign_huge(second, n, kNoIndex);
  }
  void add(Index v, Index smallest) {
    ++fans[v];
    if (smallest < first[v]) {
      second[v] = first[v];
      first[v] = smallest;
    } else if (smallest < second[v]) {
      second[v] = smallest;
    }
  }
  std::vector<Index>& fans;
  std::vector<Index>& first;
  std::vector<Index>& second;
};

// Counts the fans around every vertex: first the open ones, each starting after an
// unpaired incoming corner, then the closed ones among the corners not yet visited. Two or
// more fans make a complex vertex, reported at the first face of its second fan.
void check_fans(Topology& t) {
  const Index nc = Index(t.succ.size());
  FanTally tally(t.scratch, t.n_vertices);
  detail::UnsetArray<Index>& visited = t.scratch.corners;
  visited.assign(nc, 0);
  for (Index c = 0; c < nc; ++c)
    if (t.succ[c] != kNoIndex && !is_corner(t.mate[c]))
      tally.add(t.target(c), walk_fan(t, t.succ[c], visited));
  for (Index c = 0; c < nc; ++c)
    if (t.succ[c] != kNoIndex && !visited[c]) tally.add(t.origin(c), walk_fan(t, c, visited));
  for (Index v = 0; v < t.n_vertices; ++v)
    if (tally.fans[v] >= 2 && !t.vertex_unchecked[v])
      t.problems.push_back({BuildProblemKind::ComplexVertex, t.face_of(tally.second[v]), v,
                            tally.fans[v], tally.first[v]});
}

// Non-finite positions of the vertices that would enter the mesh (a dropped isolated
// vertex does not, so its position does not matter).
void check_positions(Topology& t, const BuildOptions& options) {
  const bool is_dropping = options.isolated == IsolatedVertices::Drop;
  for (Index v = 0; v < t.n_vertices; ++v) {
    const glm::dvec3& p = t.soup->positions[v];
    if (is_dropping && !t.vertex_used[v]) continue;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      t.problems.push_back({BuildProblemKind::NonFiniteCoordinate, kNoIndex, v});
  }
}

}  // namespace

Index face_of(const PolygonSoup& soup, Index c) {
  if (c == kNoIndex) return kNoIndex;
  // Corners are stored face after face, so face_begin is sorted.
  const auto it = std::upper_bound(soup.face_begin.begin(), soup.face_begin.end(), c);
  return Index(it - soup.face_begin.begin() - 1);
}

void check_structure(const PolygonSoup& soup, const char* caller) {
  const auto& begin = soup.face_begin;
  const std::string where = std::string(caller) + ": malformed soup (";
  if (begin.empty() || begin.front() != 0)
    throw InvalidInput(where + "face_begin must start with 0)");
  for (std::size_t f = 0; f + 1 < begin.size(); ++f)
    if (begin[f + 1] < begin[f])
      throw InvalidInput(where + "face_begin[" + std::to_string(f + 1) +
                         "] = " + std::to_string(begin[f + 1]) + " is less than face_begin[" +
                         std::to_string(f) + "] = " + std::to_string(begin[f]) + ")");
  if (begin.back() != soup.corners.size())
    throw InvalidInput(where + "face_begin ends at " + std::to_string(begin.back()) +
                       " but there are " + std::to_string(soup.corners.size()) + " corners)");
  if (soup.corners.size() > kMaxCorners || soup.positions.size() >= kErased ||
      soup.n_faces() >= kErased)
    throw InvalidInput(std::string(caller) + ": soup too large for 32-bit indices (" +
                       std::to_string(soup.positions.size()) + " vertices, " +
                       std::to_string(soup.n_faces()) + " faces, " +
                       std::to_string(soup.corners.size()) + " corners)");
}

namespace {

bool is_triangle_soup(const PolygonSoup& soup) {
  for (std::size_t f = 0; f < soup.face_begin.size(); ++f)
    if (soup.face_begin[f] != 3 * f) return false;
  return true;
}

}  // namespace

Topology analyse(const PolygonSoup& soup, const BuildOptions& options, const char* caller,
                 PolygonSoup* owned) {
  check_structure(soup, caller);
  Topology t;
  t.soup = &soup;
  t.n_vertices = soup.positions.size();
  t.n_faces = soup.n_faces();
  if (owned != nullptr && is_triangle_soup(soup)) {
    detail::free_array(owned->face_begin);
    t.is_triangles = true;
  }
  detail::assign_huge(t.vertex_used, t.n_vertices, char(0));
  detail::assign_huge(t.vertex_unchecked, t.n_vertices, char(0));
  detail::reserve_huge(t.succ, soup.corners.size());
  detail::reserve_huge(t.mate, soup.corners.size());
  t.succ.resize(soup.corners.size());  // unset: check_face writes every face's corners
  t.mate.resize(soup.corners.size());  // unset: check_face or pair_bucket writes each
  std::vector<Index> stamp;            // allocated by the first face of more than 8 corners
  for (Index f = 0; f < t.n_faces; ++f) check_face(t, f, stamp);
  group_edges(t);
  check_fans(t);
  check_positions(t, options);
  return t;
}

void restore_face_offsets(const Topology& topology, PolygonSoup& owned) {
  if (!topology.is_triangles) return;
  owned.face_begin.resize(topology.n_faces + 1);
  for (std::size_t f = 0; f <= topology.n_faces; ++f) owned.face_begin[f] = 3 * f;
}

}  // namespace dgp::build
