#include "mesh/compare.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <limits>

#include <glm/geometric.hpp>

#include "mesh/errors.h"

namespace dgp {
namespace {

constexpr Index kNone = kNoIndex;

// Shortest round-trip decimal, so two positions that print alike are alike.
std::string number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string point(const glm::dvec3& p) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&& (PR 105329).
  std::string text = "(";
  text += number(p.x);
  text += ", ";
  text += number(p.y);
  text += ", ";
  text += number(p.z);
  return text += ")";
}

std::string counted(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

std::string counts_of(const Mesh& m) {
  return counted(m.n_vertices(), "vertex", "vertices") + ", " +
         counted(m.n_edges(), "edge", "edges") + ", " + counted(m.n_faces(), "face", "faces");
}

// Raw reads that never trust the records: the mesh under comparison may be broken, and a
// broken next must end in a message, not in a loop or an out-of-range read.
struct Side {
  const Mesh& mesh;

  bool live(Index h) const {
    return h < mesh.halfedge_slots() && !mesh.is_erased(ElementKind::Halfedge, h);
  }
  // A record whose next, origin and face all name live elements.
  bool sound(Index h) const {
    if (!live(h)) return false;
    const HalfedgeRecord& r = mesh.halfedge_record(h);
    const bool face_ok = r.face == kNone ||
                         (r.face < mesh.face_slots() && !mesh.is_erased(ElementKind::Face, r.face));
    return live(r.next) && r.vertex < mesh.vertex_slots() &&
           !mesh.is_erased(ElementKind::Vertex, r.vertex) && face_ok;
  }
  Index next(Index h) const { return mesh.halfedge_record(h).next; }
  Index origin(Index h) const { return mesh.halfedge_record(h).vertex; }
  Index face(Index h) const { return mesh.halfedge_record(h).face; }

  // Halfedges in h's next cycle, or -1 if the cycle is broken or does not close.
  long cycle_length(Index h) const {
    long n = 0;
    Index g = h;
    do {
      if (!live(g) || ++n > long(mesh.halfedge_slots())) return -1;
      g = next(g);
    } while (g != h);
    return n;
  }
  // Outgoing halfedges of h's origin (via twin().next()), or -1 if the fan is broken.
  long fan_size(Index h) const {
    long n = 0;
    Index g = h;
    do {
      if (!live(g) || !live(g ^ 1u) || ++n > long(mesh.halfedge_slots())) return -1;
      g = next(g ^ 1u);
    } while (g != h);
    return n;
  }
  std::string name(Index h) const {
    std::string text = "h";
    text += std::to_string(h);
    text += " (v";
    text += std::to_string(origin(h));
    text += " -> v";
    text += std::to_string(origin(h ^ 1u));
    return text += ")";
  }
};

// The lock-step walk. Your mesh is `a`, the expected mesh `b`.
class Matcher {
 public:
  Matcher(const Mesh& a, const Mesh& b)
      : a_{a},
        b_{b},
        h_ab_(a.halfedge_slots(), kNone),
        h_ba_(b.halfedge_slots(), kNone),
        v_ab_(a.vertex_slots(), kNone),
        v_ba_(b.vertex_slots(), kNone),
        f_ab_(a.face_slots(), kNone),
        f_ba_(b.face_slots(), kNone),
        parent_(a.halfedge_slots(), kNone),
        step_(a.halfedge_slots(), 0),
        loop_seen_(a.halfedge_slots(), false) {}

  // Walks from the anchors; false with mismatch() set at the first difference.
  bool walk(Index anchor_a, Index anchor_b);
  bool check_leftovers();
  bool check_positions(const CompareOptions& options, CompareResult& result) const;
  void fill(CompareResult& result) const;
  const std::string& mismatch() const { return mismatch_; }

 private:
  bool match(Index x, Index y, Index parent, char step);
  bool check_pair(Index x, Index y);
  bool check_face(Index x, Index y);
  bool check_loop(Index x, Index y);
  bool check_vertex(Index x, Index y);
  bool fail(Index x, const std::string& what);
  std::string where(Index x) const;

  Side a_, b_;
  std::vector<Index> h_ab_, h_ba_, v_ab_, v_ba_, f_ab_, f_ba_;
  std::vector<Index> parent_;  // the halfedge of yours the walk came from
  std::vector<char> step_;     // 'n' (next) or 't' (twin) taken from the parent
  std::vector<bool> loop_seen_;
  std::deque<Index> queue_;
  std::size_t matched_ = 0;
  std::string mismatch_;
};

// "after following next 2 times and twin once from the anchor" for the walk's path to x.
std::string Matcher::where(Index x) const {
  std::vector<std::pair<char, int>> runs;
  std::size_t steps = 0;
  for (Index h = x; parent_[h] != kNone; h = parent_[h], ++steps) {
    if (!runs.empty() && runs.back().first == step_[h]) {
      ++runs.back().second;
    } else {
      runs.push_back({step_[h], 1});
    }
  }
  if (runs.empty()) return "at the anchor";
  if (runs.size() > 6) {
    std::string text = "after ";
    text += std::to_string(steps);
    return text += " steps from the anchor";
  }
  std::string text = "after following ";
  for (std::size_t i = runs.size(); i-- > 0;) {
    const auto [step, n] = runs[i];
    text += step == 'n' ? "next" : "twin";
    if (n == 1) {
      text += " once";
    } else {
      text += ' ';
      text += std::to_string(n);
      text += " times";
    }
    text += i == 0 ? "" : (i == 1 ? " and " : ", ");
  }
  return text + " from the anchor";
}

bool Matcher::fail(Index x, const std::string& what) {
  mismatch_ = where(x) + ", " + what;
  return false;
}

bool Matcher::walk(Index anchor_a, Index anchor_b) {
  if (!match(anchor_a, anchor_b, kNone, 0)) return false;
  while (!queue_.empty()) {
    const Index x = queue_.front();
    queue_.pop_front();
    const Index y = h_ab_[x];
    if (!match(a_.next(x), b_.next(y), x, 'n') || !match(x ^ 1u, y ^ 1u, x, 't')) return false;
  }
  return true;
}

bool Matcher::match(Index x, Index y, Index parent, char step) {
  if (h_ab_[x] == y && h_ba_[y] == x) return true;
  if (h_ab_[x] != kNone || h_ba_[y] != kNone) {
    // Reached again along another path, and the two meshes disagree about where it leads.
    const std::string via =
        std::string(step == 'n' ? "next" : "twin") + " of your h" + std::to_string(parent);
    return fail(parent, "the " + via + " is " + a_.name(x) +
                            ", which the walk already matched differently: the connectivity "
                            "around your vertex v" +
                            std::to_string(a_.origin(x)) + " differs");
  }
  if (!b_.sound(y)) {
    throw InvalidInput("compare_meshes: the expected mesh is broken at h" + std::to_string(y));
  }
  h_ab_[x] = y;
  h_ba_[y] = x;
  parent_[x] = parent;
  step_[x] = step;
  ++matched_;
  if (!a_.sound(x)) {
    return fail(
        x, "your h" + std::to_string(x) + " has a broken record (run 'dgp validate' on your mesh)");
  }
  queue_.push_back(x);
  return check_pair(x, y);
}

bool Matcher::check_pair(Index x, Index y) {
  const bool a_boundary = a_.face(x) == kNone;
  if (a_boundary != (b_.face(y) == kNone)) {
    return fail(x, "your halfedge " + a_.name(x) +
                       (a_boundary ? " is on the boundary but the expected halfedge is not"
                                   : " has a face but the expected halfedge is on the boundary"));
  }
  if (!(a_boundary ? check_loop(x, y) : check_face(x, y))) return false;
  return check_vertex(x, y);
}

bool Matcher::check_face(Index x, Index y) {
  const Index fa = a_.face(x);
  const Index fb = b_.face(y);
  if (f_ab_[fa] == fb && f_ba_[fb] == fa) return true;
  const std::string face = "face f" + std::to_string(fa);
  if (f_ab_[fa] != kNone || f_ba_[fb] != kNone) {
    return fail(x, "your " + face +
                       " does not correspond to one expected face (the faces "
                       "around it are connected differently)");
  }
  const long da = a_.cycle_length(x);
  const long db = b_.cycle_length(y);
  if (da != db) {
    if (da < 0) return fail(x, "your " + face + " is not a closed cycle (run 'dgp validate')");
    return fail(x, "your " + face + " has " + std::to_string(da) +
                       " corners but the expected face has " + std::to_string(db));
  }
  f_ab_[fa] = fb;
  f_ba_[fb] = fa;
  return true;
}

bool Matcher::check_loop(Index x, Index y) {
  if (loop_seen_[x]) return true;
  const long la = a_.cycle_length(x);
  const long lb = b_.cycle_length(y);
  if (la < 0)
    return fail(x, "your boundary loop through h" + std::to_string(x) +
                       " does not close (run 'dgp validate')");
  for (Index g = x, i = 0; i < Index(la); g = a_.next(g), ++i) loop_seen_[g] = true;
  if (la == lb) return true;
  return fail(x, "your boundary loop through " + a_.name(x) + " has " + std::to_string(la) +
                     " edges but the expected boundary loop has " + std::to_string(lb));
}

bool Matcher::check_vertex(Index x, Index y) {
  const Index va = a_.origin(x);
  const Index vb = b_.origin(y);
  if (v_ab_[va] == vb && v_ba_[vb] == va) return true;
  const std::string vertex = "vertex v" + std::to_string(va);
  if (v_ab_[va] != kNone || v_ba_[vb] != kNone) {
    return fail(x, "your " + vertex +
                       " would have to match two different expected vertices "
                       "(the edges around it are connected differently)");
  }
  const long da = a_.fan_size(x);
  const long db = b_.fan_size(y);
  if (da != db) {
    if (da < 0) return fail(x, "the edges around your " + vertex + " do not form a fan");
    return fail(x, "your " + vertex + " has " + std::to_string(da) +
                       " neighbours but the expected vertex has " + std::to_string(db));
  }
  v_ab_[va] = vb;
  v_ba_[vb] = va;
  return true;
}

// Live elements of one side that the walk did not reach, as a message ("" if none).
std::string unmatched(const Mesh& m, ElementKind kind, const std::vector<Index>& map, Index stride,
                      bool is_yours) {
  std::size_t n = 0;
  Index example = kNone;
  for (Index i = 0; i < m.slots(kind); ++i) {
    if (m.is_erased(kind, i) || map[i * stride] != kNone) continue;
    if (n++ == 0) example = i;
  }
  if (n == 0) return "";
  const char* singular = kind_name(kind);
  const std::string plural = kind == ElementKind::Vertex ? "vertices" : singular + std::string("s");
  const std::string what = n == 1 ? std::string(singular) : plural;
  const std::string name = element_name(kind, example);
  return is_yours ? "your mesh has " + std::to_string(n) + " " + what +
                        " that the expected mesh does not (e.g. " + name + ")"
                  : "the expected mesh has " + std::to_string(n) + " " + what +
                        " that your mesh does not (e.g. expected " + name + ")";
}

bool Matcher::check_leftovers() {
  const struct {
    ElementKind kind;
    const std::vector<Index>& ab;
    const std::vector<Index>& ba;
    Index stride;
  } kinds[] = {{ElementKind::Face, f_ab_, f_ba_, 1},
               {ElementKind::Edge, h_ab_, h_ba_, 2},
               {ElementKind::Vertex, v_ab_, v_ba_, 1}};
  for (const auto& k : kinds) {
    mismatch_ = unmatched(a_.mesh, k.kind, k.ab, k.stride, true);
    if (mismatch_.empty()) mismatch_ = unmatched(b_.mesh, k.kind, k.ba, k.stride, false);
    if (!mismatch_.empty()) return false;
  }
  return true;
}

double bounding_box_diagonal(const Mesh& m) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi = -lo;
  for (Index v = 0; v < m.vertex_slots(); ++v) {
    if (m.is_erased(ElementKind::Vertex, v)) continue;
    lo = glm::min(lo, m.vertex_position(v));
    hi = glm::max(hi, m.vertex_position(v));
  }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
}

bool Matcher::check_positions(const CompareOptions& options, CompareResult& result) const {
  result.tolerance = options.tolerance * (options.relative ? bounding_box_diagonal(b_.mesh) : 1.0);
  for (Index va = 0; va < v_ab_.size(); ++va) {
    if (v_ab_[va] == kNone) continue;
    const glm::dvec3 pa = a_.mesh.vertex_position(va);
    const glm::dvec3 pb = b_.mesh.vertex_position(v_ab_[va]);
    const double d = glm::length(pa - pb);
    result.max_distance = std::max(result.max_distance, d);
    // Written so that a NaN distance fails too.
    if (!(d <= result.tolerance) && result.mismatch.empty()) {
      result.mismatch = "vertex v" + std::to_string(va) + " is at " + point(pa) +
                        " but the expected vertex is at " + point(pb) + " (distance " + number(d) +
                        " > tolerance " + number(result.tolerance) + ")";
    }
  }
  return result.mismatch.empty();
}

void Matcher::fill(CompareResult& result) const {
  result.vertex_map = v_ab_;
  result.halfedge_map = h_ab_;
  result.face_map = f_ab_;
  result.matched_halfedges = matched_;
}

Index anchor_index(const Mesh& m, Halfedge h, const char* which) {
  if (h.mesh() != nullptr && h.mesh() != &m) {
    throw InvalidInput(std::string("compare_meshes: ") + which + " anchor belongs to another mesh");
  }
  if (h.index() >= m.halfedge_slots() || m.is_erased(ElementKind::Halfedge, h.index())) {
    throw InvalidInput(std::string("compare_meshes: ") + which + " anchor " +
                       element_name(ElementKind::Halfedge, h.index()) +
                       " is out of range or erased");
  }
  return h.index();
}

bool same_counts(const Mesh& a, const Mesh& b) {
  return a.n_vertices() == b.n_vertices() && a.n_edges() == b.n_edges() &&
         a.n_faces() == b.n_faces();
}

}  // namespace

CompareResult compare_meshes(const Mesh& yours, Halfedge your_anchor, const Mesh& expected,
                             Halfedge expected_anchor, const CompareOptions& options) {
  const Index x = anchor_index(yours, your_anchor, "your");
  const Index y = anchor_index(expected, expected_anchor, "the expected");
  Matcher matcher(yours, expected);
  CompareResult result;
  const bool structure = matcher.walk(x, y) && matcher.check_leftovers();
  matcher.fill(result);
  if (!structure) {
    result.mismatch = matcher.mismatch();
    // A count difference explains many a local mismatch; say it too.
    if (!same_counts(yours, expected)) {
      result.mismatch +=
          " (your mesh: " + counts_of(yours) + "; expected: " + counts_of(expected) + ")";
    }
    return result;
  }
  result.equal = !options.compare_positions || matcher.check_positions(options, result);
  return result;
}

namespace {

// What an anchor must share with its match: boundary status, face (or loop) degree and
// origin degree. -1 entries mark a broken record, which matches nothing.
struct Signature {
  bool boundary = false;
  long cycle = -1;
  long fan = -1;
  bool operator==(const Signature&) const = default;
};

Signature signature(const Mesh& m, Index h) {
  const Side side{m};
  if (!side.sound(h)) return {};
  return {side.face(h) == kNone, side.cycle_length(h), side.fan_size(h)};
}

}  // namespace

CompareResult compare_meshes_any_anchor(const Mesh& yours, Halfedge your_anchor,
                                        const Mesh& expected, const CompareOptions& options) {
  const Index x = anchor_index(yours, your_anchor, "your");
  const Signature wanted = signature(yours, x);
  // Different counts can never be equal: one attempt, from a look-alike if there is one,
  // gives the message.
  const bool hopeless = !same_counts(yours, expected);
  Index fallback = kNone;
  CompareResult best;
  bool tried = false;
  for (Index y = 0; y < expected.halfedge_slots(); ++y) {
    if (expected.is_erased(ElementKind::Halfedge, y)) continue;
    if (fallback == kNone) fallback = y;
    if (!(signature(expected, y) == wanted)) continue;
    CompareResult attempt =
        compare_meshes(yours, your_anchor, expected, expected.halfedge(y), options);
    if (attempt.equal || hopeless) return attempt;
    if (!tried || attempt.matched_halfedges > best.matched_halfedges) best = std::move(attempt);
    tried = true;
  }
  if (hopeless && fallback != kNone) {
    return compare_meshes(yours, your_anchor, expected, expected.halfedge(fallback), options);
  }
  if (!tried) {
    best.mismatch = "no halfedge of the expected mesh looks like your h" + std::to_string(x) +
                    " (same boundary status, face degree and origin degree)";
  }
  return best;
}

bool identical_records(const Mesh& a, const Mesh& b) {
  if (a.halfedge_slots() != b.halfedge_slots() || a.vertex_slots() != b.vertex_slots() ||
      a.face_slots() != b.face_slots() || a.positions() != b.positions()) {
    return false;
  }
  for (Index h = 0; h < a.halfedge_slots(); ++h) {
    if (!(a.halfedge_record(h) == b.halfedge_record(h))) return false;
  }
  for (Index v = 0; v < a.vertex_slots(); ++v) {
    if (a.vertex_halfedge(v) != b.vertex_halfedge(v)) return false;
  }
  for (Index f = 0; f < a.face_slots(); ++f) {
    if (a.face_halfedge(f) != b.face_halfedge(f)) return false;
  }
  return true;
}

}  // namespace dgp
