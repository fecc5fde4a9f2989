#pragma once
// Internal to the validator (validate*.cpp, describe.cpp): the per-element checks that the
// whole-mesh pass and validate_local share. Everything here reads raw records and checks
// each index before following it, so it never reads out of range, and every walk ends.

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "mesh/validate.h"

namespace dgp::detail {

// "h7", "h-" (unset), "h7(erased)", "h99(out of range)": a reference as found in a record.
std::string ref_name(const Mesh& mesh, ElementKind kind, Index index);
// A number for a message: "%g", so tiny areas and NaN read as such.
std::string format_number(double x);

// Collects violations up to the cap, counting all of them. The explanation is a callable so
// that no string is built for violations beyond the cap.
class Reporter {
 public:
  Reporter(ValidationReport& report, std::size_t cap) : report_(report), cap_(cap) {}
  template <class Explain>
  void add(ElementKind kind, Index index, Invariant invariant, Explain&& explain,
           Severity severity = Severity::Error) {
    ++report_.total;
    if (report_.violations.size() < cap_)
      report_.violations.push_back({kind, index, invariant, severity, explain()});
  }

 private:
  ValidationReport& report_;
  std::size_t cap_;
};

// How a walk along next (a face cycle) or twin().next() (a vertex fan) ended.
enum class WalkEnd {
  Closed,  // came back to its start
  Broken,  // the step from `at` reads an unset, out-of-range or erased index
  Left,    // `at` no longer belongs to the orbit (another face, another origin)
  Looped,  // entered a loop that does not pass through the start
};

struct Walk {
  std::vector<Index> halfedges;  // visited in order; all live, all belonging to the orbit
  WalkEnd end = WalkEnd::Broken;
  Index at = kNoIndex;
  bool is_closed() const { return end == WalkEnd::Closed; }
};

// True only if validate() would report nothing; false when in doubt [O(V + H + F)].
// validate() runs it first and the full, explaining check only when it fails.
bool is_valid_fast(const Mesh& mesh, const ValidateOptions& options);

// Brent's cycle detection: `saved` jumps ahead at powers of two, so a walk trapped in a
// loop of length L that misses its start meets `saved` again within O(tail + L) steps.
struct LoopGuard {
  Index saved;
  std::size_t power = 1, steps = 0;
  bool revisits(Index next) {
    if (next == saved) return true;
    if (++steps == power) saved = next, power *= 2, steps = 0;
    return false;
  }
};

// The checks of single elements. Each check_* first runs an inline predicate that is at
// least as strict as the full check and costs a few loads on a valid element; only when it
// fails does the out-of-line report_* run the full check and explain what it finds. `local`
// switches duplicate-edge reporting from "once, by the smaller endpoint" (whole mesh) to
// "from every checked endpoint, once per edge".
class Checker {
 public:
  Checker(const Mesh& mesh, const ValidateOptions& options, ValidationReport& report,
          bool is_local);

  bool is_live_halfedge(Index h) const { return h < n_halfedges_ && record(h).vertex != kErased; }
  bool is_live_vertex(Index v) const {
    return v < n_vertices_ && mesh_.vertex_halfedge(v) != kErased;
  }
  bool is_live_face(Index f) const { return f < n_faces_ && mesh_.face_halfedge(f) != kErased; }
  const HalfedgeRecord& record(Index h) const { return mesh_.halfedge_record(h); }
  const Mesh& mesh() const { return mesh_; }
  Reporter& reporter() { return reporter_; }

  // Record of one live halfedge: twin-erased, references, next-prev, halfedge-origin,
  // boundary-loop [O(1)].
  void check_halfedge(Index h) {
    if (!is_clean_halfedge(h)) report_halfedge(h);
  }
  // Record of one live face and its cycle (left in `cycle`): face-halfedge, face-cycle,
  // face-degree, face-simple, next-cycle [O(degree)].
  void check_face(Index f, Walk& cycle) {
    if (!is_clean_triangle(f, cycle)) report_face(f, cycle);
  }
  // Record of one live vertex and its fan (left in `fan`): vertex-halfedge, isolated-vertex,
  // vertex-fan, boundary-gap, boundary-halfedge, duplicate-edge, finite-position [O(degree)].
  // `has_outgoing`: some live halfedge is known to start at v.
  void check_vertex(Index v, bool has_outgoing, Walk& fan) {
    if (!is_clean_vertex(v, fan)) report_vertex(v, has_outgoing, fan);
  }

  // Follows next from `start` while the halfedges lie in `face` [O(length)].
  void walk_cycle(Index start, Index face, Walk& walk) const;
  // Follows twin().next() from `start` while the halfedges start at v [O(degree)].
  void walk_fan(Index v, Index start, Walk& walk) const;
  // The other way round, prev().twin(), to gather the rest of a fan that does not close.
  void walk_fan_backward(Index v, Index start, Walk& walk) const;
  // Whether v's halfedge is live and starts at v, so that its fan can be walked.
  bool has_fan_start(Index v) const;
  // "next(h83) is unset", "it reaches h81 again", ...: why a walk did not close.
  std::string why_open(const Walk& walk, bool is_fan) const;

 private:
  bool is_clean_halfedge(Index h) const;
  bool is_clean_triangle(Index f, Walk& cycle) const;
  bool is_clean_vertex(Index v, Walk& fan) const;
  void report_halfedge(Index h);
  void report_face(Index f, Walk& cycle);
  void report_vertex(Index v, bool has_outgoing, Walk& fan);
  bool check_reference(ElementKind kind, Index index, const char* field, ElementKind target,
                       Index value);
  void check_next_prev(Index h, const HalfedgeRecord& r);
  void check_origin(Index h, const HalfedgeRecord& r);
  void check_face_cycle(Index f, const Walk& cycle);
  void check_boundary(Index v, const Walk& fan);
  void check_duplicates(Index v, const Walk& fan);
  std::string name(ElementKind kind, Index index) const { return ref_name(mesh_, kind, index); }

  const Mesh& mesh_;
  const ValidateOptions& options_;
  Reporter reporter_;
  bool is_local_;
  std::size_t n_halfedges_, n_vertices_, n_faces_;
  std::vector<std::pair<Index, Index>> tips_;  // scratch: (tip vertex, halfedge) of a fan
  std::vector<Index> duplicates_;              // local mode: duplicate edges reported
};

// --- inline: the walks and the fast predicates, called once per element ---

// Ends a walk (a helper so that the walkers read as one loop each).
inline void end_walk(Walk& walk, WalkEnd end, Index at) {
  walk.end = end;
  walk.at = at;
}

inline void Checker::walk_cycle(Index start, Index face, Walk& walk) const {
  walk.halfedges.clear();
  LoopGuard guard{start};
  Index cur = start;
  for (std::size_t steps = 0; steps <= n_halfedges_; ++steps) {
    walk.halfedges.push_back(cur);
    const Index next = record(cur).next;
    if (!is_live_halfedge(next)) return end_walk(walk, WalkEnd::Broken, cur);
    if (next == start) return end_walk(walk, WalkEnd::Closed, start);
    if (record(next).face != face) return end_walk(walk, WalkEnd::Left, next);
    if (guard.revisits(next)) return end_walk(walk, WalkEnd::Looped, next);
    cur = next;
  }
  end_walk(walk, WalkEnd::Looped, cur);
}

inline void Checker::walk_fan(Index v, Index start, Walk& walk) const {
  walk.halfedges.clear();
  LoopGuard guard{start};
  Index cur = start;
  for (std::size_t steps = 0; steps <= n_halfedges_; ++steps) {
    walk.halfedges.push_back(cur);
    const Index twin = cur ^ 1;
    if (!is_live_halfedge(twin)) return end_walk(walk, WalkEnd::Broken, twin);
    const Index next = record(twin).next;
    if (!is_live_halfedge(next)) return end_walk(walk, WalkEnd::Broken, twin);
    if (next == start) return end_walk(walk, WalkEnd::Closed, start);
    if (record(next).vertex != v) return end_walk(walk, WalkEnd::Left, next);
    if (guard.revisits(next)) return end_walk(walk, WalkEnd::Looped, next);
    cur = next;
  }
  end_walk(walk, WalkEnd::Looped, cur);
}

inline bool Checker::is_clean_halfedge(Index h) const {
  const HalfedgeRecord& r = record(h);
  const HalfedgeRecord& t = record(h ^ 1);
  if (t.vertex == kErased || !is_live_halfedge(r.next) || !is_live_halfedge(r.prev) ||
      !is_live_vertex(r.vertex) || t.vertex == r.vertex)
    return false;
  if (r.face != kNoIndex && !is_live_face(r.face)) return false;
  const HalfedgeRecord& n = record(r.next);
  if (n.prev != h || record(r.prev).next != h || n.vertex != t.vertex) return false;
  return r.face != kNoIndex || (n.face == kNoIndex && r.next != (h ^ 1));
}

inline bool Checker::is_clean_triangle(Index f, Walk& cycle) const {
  const Index h0 = mesh_.face_halfedge(f);
  if (!is_live_halfedge(h0)) return false;
  const HalfedgeRecord& r0 = record(h0);
  if (r0.face != f || !is_live_halfedge(r0.next)) return false;
  const Index h1 = r0.next;
  const HalfedgeRecord& r1 = record(h1);
  if (r1.face != f || !is_live_halfedge(r1.next)) return false;
  const Index h2 = r1.next;
  const HalfedgeRecord& r2 = record(h2);
  if (r2.face != f || r2.next != h0 || h0 == h1 || h1 == h2) return false;
  if (r0.vertex == r1.vertex || r1.vertex == r2.vertex || r0.vertex == r2.vertex) return false;
  cycle.halfedges.assign({h0, h1, h2});
  cycle.end = WalkEnd::Closed;
  cycle.at = h0;
  return true;
}

inline bool Checker::is_clean_vertex(Index v, Walk& fan) const {
  const glm::dvec3& p = mesh_.vertex_position(v);
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return false;
  const Index vh = mesh_.vertex_halfedge(v);
  if (!is_live_halfedge(vh) || record(vh).vertex != v) return false;
  walk_fan(v, vh, fan);
  const std::size_t degree = fan.halfedges.size();
  if (!fan.is_closed() || degree > 16) return false;
  Index tips[16];
  int gaps = 0;
  for (std::size_t i = 0; i < degree; ++i) {
    const Index h = fan.halfedges[i];
    gaps += record(h).face == kNoIndex;
    tips[i] = record(h ^ 1).vertex;
    for (std::size_t j = 0; j < i; ++j)
      if (tips[j] == tips[i]) return false;
  }
  return gaps == 0 || (gaps == 1 && record(vh).face == kNoIndex);
}

}  // namespace dgp::detail
