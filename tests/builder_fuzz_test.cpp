// Protects the builder against any input: random and damaged soups never crash, and
// check_soup agrees exactly with a slow, independent statement of the rules (std::map and
// union-find); every mesh built is valid and round-trips. Also a hidden 1M-face timing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "builder_soups.h"

using namespace dgp;
using namespace dgp::builder_test;

namespace {

using ProblemKey = std::tuple<BuildProblemKind, Index, Index>;  // kind, face, vertex
using EdgeUses = std::map<std::pair<Index, Index>, std::vector<std::pair<Index, Index>>>;

struct UnionFind {
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

struct OracleState {
  std::multiset<ProblemKey> problems;
  std::vector<bool> good, used, unchecked;
  EdgeUses edges;  // undirected edge -> (face, origin) of each good face's use, in face order
};

// Per-face problems; marks the faces that pass and the vertices next to those that fail.
void oracle_faces(const PolygonSoup& s, OracleState& o) {
  const Index nv = Index(s.positions.size());
  for (Index f = 0; f < s.n_faces(); ++f) {
    const auto face = s.face(f);
    bool is_in_range = true, is_repeated = false;
    for (Index v : face) {
      if (v < nv) o.used[v] = true;
      if (v >= nv) o.problems.insert({BuildProblemKind::IndexOutOfRange, f, kNoIndex});
      is_in_range = is_in_range && v < nv;
    }
    if (face.size() < 3) o.problems.insert({BuildProblemKind::TooFewVertices, f, kNoIndex});
    for (std::size_t j = 1; is_in_range && !is_repeated && j < face.size(); ++j)
      for (std::size_t i = 0; !is_repeated && i < j; ++i) {
        is_repeated = face[i] == face[j];
        if (is_repeated) o.problems.insert({BuildProblemKind::RepeatedVertex, f, face[i]});
      }
    o.good[f] = is_in_range && !is_repeated && face.size() >= 3;
    for (Index v : face)
      if (!o.good[f] && v < nv) o.unchecked[v] = true;
    for (std::size_t k = 0; o.good[f] && k < face.size(); ++k) {
      const Index a = face[k], b = face[(k + 1) % face.size()];
      o.edges[{std::min(a, b), std::max(a, b)}].push_back({f, a});
    }
  }
}

bool is_twin_pair(const std::vector<std::pair<Index, Index>>& uses) {
  return uses.size() == 2 && uses[0].second != uses[1].second;
}

// Edges used twice the same way or 3+ times, reported at the face that made them bad.
void oracle_edges(OracleState& o) {
  for (const auto& [ends, uses] : o.edges) {
    if (uses.size() == 1 || is_twin_pair(uses)) continue;
    const auto& culprit = uses.size() == 2 ? uses[1] : uses[2];
    o.problems.insert({uses.size() == 2 ? BuildProblemKind::InconsistentOrientation
                                        : BuildProblemKind::NonManifoldEdge,
                       culprit.first, culprit.second});
    o.unchecked[ends.first] = o.unchecked[ends.second] = true;
  }
}

// Fans of v: components of v's faces joined across the twin-paired edges at v; reported at
// the first face of the fan whose first face comes second.
void oracle_fans(const PolygonSoup& s, OracleState& o) {
  for (Index v = 0; v < s.positions.size(); ++v) {
    if (o.unchecked[v]) continue;
    UnionFind fans(s.n_faces());
    for (const auto& [ends, uses] : o.edges)
      if ((ends.first == v || ends.second == v) && is_twin_pair(uses))
        fans.join(uses[0].first, uses[1].first);
    std::map<std::size_t, Index> first_face;  // root -> smallest face (faces ascend)
    for (Index f = 0; f < s.n_faces(); ++f) {
      const auto face = s.face(f);
      if (o.good[f] && std::find(face.begin(), face.end(), v) != face.end())
        first_face.try_emplace(fans.find(f), f);
    }
    if (first_face.size() < 2) continue;
    std::vector<Index> starts;
    for (const auto& entry : first_face) starts.push_back(entry.second);
    std::sort(starts.begin(), starts.end());
    o.problems.insert({BuildProblemKind::ComplexVertex, starts[1], v});
  }
}

// Every problem the builder must report, found with std::map and union-find.
std::multiset<ProblemKey> oracle(const PolygonSoup& s, bool is_dropping) {
  OracleState o;
  o.good.assign(s.n_faces(), false);
  o.used.assign(s.positions.size(), false);
  o.unchecked.assign(s.positions.size(), false);
  oracle_faces(s, o);
  oracle_edges(o);
  oracle_fans(s, o);
  for (Index v = 0; v < s.positions.size(); ++v) {
    const glm::dvec3& p = s.positions[v];
    const bool is_finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    if (!is_finite && (!is_dropping || o.used[v]))
      o.problems.insert({BuildProblemKind::NonFiniteCoordinate, kNoIndex, v});
  }
  return o.problems;
}

// A random soup: degrees 0..6 (a few of 9..12, past the builder's pairwise repeat check),
// mostly in-range indices, a few NaN positions.
PolygonSoup random_soup(std::mt19937_64& rng) {
  std::uniform_int_distribution<Index> n_vertices(0, 10), n_faces(0, 8), degree(0, 6);
  std::uniform_real_distribution<double> unit(0, 1);
  PolygonSoup s;
  const Index nv = n_vertices(rng);
  for (Index v = 0; v < nv; ++v)
    s.positions.push_back({unit(rng) < 0.03 ? kNaN : unit(rng), unit(rng), unit(rng)});
  for (Index f = 0, nf = n_faces(rng); f < nf; ++f) {
    std::vector<Index> face(unit(rng) < 0.05 ? 9 + rng() % 4 : degree(rng));
    for (Index& v : face) {
      const double r = unit(rng);
      v = r < 0.02 ? kNoIndex : r < 0.05 ? nv + Index(rng() % 3) : nv ? Index(rng() % nv) : 0;
    }
    s.add_face(face);
  }
  return s;
}

// A valid soup damaged by a few random edits: drop, reverse, duplicate or rotate a face,
// glue two vertices, or add an isolated vertex. Roughly half of them stay buildable.
PolygonSoup damaged_soup(std::mt19937_64& rng) {
  // Gluing vertices of two closed components makes closed-fan complex vertices.
  const PolygonSoup bases[] = {tetrahedron(), grid(3, 3), grid(3, 2, true),
                               disjoint_union(tetrahedron(), grid(2, 1, true)),
                               disjoint_union(tetrahedron(), tetrahedron())};
  const PolygonSoup& base = bases[rng() % std::size(bases)];
  std::vector<std::vector<Index>> faces;
  for (std::size_t f = 0; f < base.n_faces(); ++f)
    faces.emplace_back(base.face(f).begin(), base.face(f).end());
  std::vector<glm::dvec3> positions = base.positions;
  for (int edit = 0, n = int(rng() % 4); edit < n && !faces.empty(); ++edit) {
    auto& face = faces[rng() % faces.size()];
    switch (rng() % 6) {
      case 0: faces.erase(faces.begin() + std::ptrdiff_t(&face - faces.data())); break;
      case 1: std::reverse(face.begin(), face.end()); break;
      case 2: faces.push_back(face); break;
      case 3: std::rotate(face.begin(), face.begin() + 1, face.end()); break;
      case 4: {
        const Index a = Index(rng() % positions.size()), b = Index(rng() % positions.size());
        for (auto& g : faces) std::replace(g.begin(), g.end(), a, b);
        break;
      }
      default: positions.push_back({1, 2, 3}); break;
    }
  }
  PolygonSoup s;
  s.positions = positions;
  for (const auto& f : faces) s.add_face(f);
  return s;
}

// One fuzz case: check_soup agrees with the oracle, and build_mesh either throws BuildError
// with the same problems or returns a valid mesh that round-trips. Tallies the outcome.
struct FuzzTally {
  std::size_t n_built = 0, n_rejected = 0;
  std::set<BuildProblemKind> kinds_seen;
};

void fuzz_one(const PolygonSoup& soup, bool is_dropping, FuzzTally& tally) {
  BuildOptions options;
  options.isolated = is_dropping ? IsolatedVertices::Drop : IsolatedVertices::Keep;
  options.max_problems = std::numeric_limits<std::size_t>::max();
  const auto problems = check_soup(soup, options);
  std::multiset<ProblemKey> found;
  for (const auto& p : problems) {
    found.insert({p.kind, p.face, p.vertex});
    tally.kinds_seen.insert(p.kind);
  }
  REQUIRE(found == oracle(soup, is_dropping));
  try {
    const BuildResult r = build_mesh(soup, options);
    REQUIRE(problems.empty());
    require_valid(r.mesh, !is_dropping);
    REQUIRE(r.mesh.n_faces() == soup.n_faces());
    REQUIRE(r.mesh.n_vertices() + r.dropped_isolated == soup.positions.size());
    const PolygonSoup back = to_soup(r.mesh);
    PolygonSoup expected = soup;
    for (Index& v : expected.corners) v = r.vertex_map[v];
    REQUIRE(back.corners == expected.corners);
    REQUIRE(back.face_begin == expected.face_begin);
    if (!is_dropping) REQUIRE(back == soup);
    ++tally.n_built;
  } catch (const BuildError& e) {
    REQUIRE(e.total() == problems.size());
    REQUIRE(e.problems().size() == problems.size());
    ++tally.n_rejected;
  }
}

}  // namespace

TEST_CASE("random soups never crash and agree with a slow oracle", "[builder][fuzz]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  FuzzTally tally;
  for (int i = 0; i < 1500; ++i) {
    INFO("case " << i);
    const PolygonSoup soup = (i % 2 == 0) ? random_soup(rng) : damaged_soup(rng);
    fuzz_one(soup, rng() % 2 == 0, tally);
  }
  // Both outcomes and every kind of problem must be exercised, or the fuzz proves little.
  CHECK(tally.n_built > 200);
  CHECK(tally.n_rejected > 200);
  CHECK(tally.kinds_seen.size() == 7);
}

// Hidden by default (run with: builder_test "[.slow]"): times a ~1M-face build.
TEST_CASE("a million-face soup builds in linear time", "[.slow][builder]") {
  const PolygonSoup soup = grid(708, 708, true);
  const auto start = std::chrono::steady_clock::now();
  const Mesh m = mesh_from_soup(soup);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "build_mesh: " << soup.n_faces() << " faces in " << seconds << " s\n";
  CHECK(m.n_faces() == soup.n_faces());
  CHECK(euler(m) == 1);
  require_valid(m);
}
