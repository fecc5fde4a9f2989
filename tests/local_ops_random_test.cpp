// Protects assignment A1 with seeded random sequences of operations (every operation
// followed by a full validation; a refusal must leave the mesh bit for bit unchanged; a
// failure prints its seed and step), and checks the track tables.
#include <algorithm>
#include <initializer_list>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "local_ops_fixtures.h"
#include "mesh/io.h"
#include "mesh/primitives.h"

using namespace dgp;
using namespace dgp::test;

namespace {

enum class Op { Flip, Split, Collapse, Dissolve, Triangulate, CollapseFace, Extrude };
constexpr int kOpCount = 7;

long triangle_sides(Edge e) {
  long n = 0;
  for (Halfedge h : {e.halfedge(), e.halfedge().twin()})
    n += !h.is_boundary() && h.face().is_triangle();
  return n;
}

template <class H>
H random_element(Mesh& m, std::mt19937_64& rng) {
  std::uniform_int_distribution<Index> pick(0, Index(m.slots(H::kind) - 1));
  for (;;)
    if (const H x(&m, pick(rng)); !m.is_erased(H::kind, x.index())) return x;
}

// Runs an edge operation; returns whether it succeeded and sets the predicted change.
bool run_edge_op(Mesh& m, Op op, Edge e, Counts& delta) {
  const long tri = triangle_sides(e);
  const glm::dvec3 mid = 0.5 * (e.v0().position() + e.v1().position());
  switch (op) {
    case Op::Flip: delta = {0, 0, 0}; return ops().flip_edge(m, e).has_value();
    case Op::Split: {
      delta = {1, 1 + tri, tri};
      const auto v = ops().split_edge(m, e);
      REQUIRE(v);  // split refuses only a pillow's edge, never met here
      REQUIRE(near(v->position(), mid));
      return true;
    }
    case Op::Collapse: {
      delta = {-1, -1 - tri, -tri};
      const auto v = ops().collapse_edge(m, e);
      if (v) REQUIRE(near(v->position(), mid));
      return v.has_value();
    }
    default: delta = {0, -1, -1}; return ops().dissolve_edge(m, e).has_value();
  }
}

// Runs a face operation; returns whether it succeeded and sets the predicted change.
bool run_face_op(Mesh& m, Op op, Face f, Counts& delta) {
  const long n = f.degree();
  long tri = 0;
  glm::dvec3 centroid(0.0);
  for (Halfedge h : f.halfedges()) {
    tri += !h.twin().is_boundary() && h.twin().face().is_triangle();
    centroid += h.vertex().position() / double(n);
  }
  switch (op) {
    case Op::Triangulate: delta = {0, n - 3, n - 3}; return ops().triangulate_face(m, f) == f;
    case Op::CollapseFace: {
      delta = {1 - n, -n - tri, -1 - tri};
      const auto v = ops().collapse_face(m, f);
      if (v) REQUIRE(near(v->position(), centroid));
      return v.has_value();
    }
    default: delta = {n, 2 * n, n}; return ops().extrude_face(m, f) == f;
  }
}

// weights[op]: relative frequency; the mesh is kept within a factor 2 of its start size by
// turning splits and extrusions into collapses when it is too large, and back when small.
struct Sequence {
  std::uint64_t seed;
  int steps;
  std::vector<int> weights;  // indexed by Op
};

Op pick_op(const Sequence& s, const Mesh& m, std::size_t start, std::mt19937_64& rng) {
  std::discrete_distribution<int> d(s.weights.begin(), s.weights.end());
  Op op = Op(d(rng));
  const bool grows = op == Op::Split || op == Op::Extrude;
  if (grows && m.n_vertices() > 2 * start) return Op::Collapse;
  if ((op == Op::Collapse || op == Op::CollapseFace) && m.n_vertices() < start / 2 + 4)
    return Op::Split;
  return op;
}

// Returns how many operations of each kind succeeded.
std::vector<int> run_sequence(Mesh m, const Sequence& s) {
  std::mt19937_64 rng(s.seed);
  const std::size_t start = m.n_vertices();
  std::vector<int> succeeded(kOpCount, 0);
  for (int step = 0; step < s.steps; ++step) {
    INFO("seed " << s.seed << ", step " << step);
    if (step % 100 == 99) m.garbage_collection();
    const Op op = pick_op(s, m, start, rng);
    const Snapshot before(m);
    const Counts start_counts = counts(m);
    Counts delta{};
    const bool is_edge_op = op <= Op::Dissolve;
    const bool done = is_edge_op ? run_edge_op(m, op, random_element<Edge>(m, rng), delta)
                                 : run_face_op(m, op, random_element<Face>(m, rng), delta);
    if (!done) {
      REQUIRE(Snapshot(m) == before);
      continue;
    }
    require_valid(m);
    REQUIRE(counts(m) == start_counts + delta);
    ++succeeded[int(op)];
  }
  return succeeded;
}

}  // namespace

TEST_CASE("random flip/split/collapse sequences on triangle meshes", "[A1][random]") {
  const std::vector<int> weights{4, 3, 3, 0, 0, 0, 0};
  std::uint64_t seed = 101;
  for (const Mesh& mesh :
       {icosphere(1), tetrahedron(), grid(6, 6), disk(3, 8), cylinder(8, 3, true)}) {
    for (int run = 0; run < 2; ++run) {
      const std::vector<int> ok = run_sequence(mesh, {seed++, 1500, weights});
      CHECK(ok[int(Op::Flip)] > 0);
      CHECK(ok[int(Op::Split)] > 0);
      CHECK(ok[int(Op::Collapse)] > 0);
    }
  }
}

TEST_CASE("random flip/split/collapse sequences on polygon meshes", "[A1][random][polygon]") {
  const std::vector<int> weights{4, 3, 3, 0, 0, 0, 0};
  std::uint64_t seed = 201;
  for (const Mesh& mesh : {cube(), torus(8, 6), uv_sphere(8, 5), grid(5, 5, false)}) {
    const std::vector<int> ok = run_sequence(mesh, {seed++, 2000, weights});
    CHECK(ok[int(Op::Flip)] > 0);
    CHECK(ok[int(Op::Collapse)] > 0);
  }
}

TEST_CASE("random sequences of every operation, extra credit included", "[A1][random][extra]") {
  const std::vector<int> weights{3, 3, 3, 1, 1, 1, 1};
  std::uint64_t seed = 301;
  for (const Mesh& mesh : {icosphere(1), cube(), torus(6, 5), disk(2, 6)}) {
    const std::vector<int> ok = run_sequence(mesh, {seed++, 1500, weights});
    for (int op = 0; op < kOpCount; ++op) CHECK(ok[op] > 0);
  }
}

TEST_CASE("random sequences on the other primitives", "[A1][random][extra]") {
  const std::vector<int> weights{3, 3, 3, 1, 1, 1, 1};
  std::uint64_t seed = 351;
  for (const Mesh& mesh : {schwarz_lantern(6, 4), cylinder(8, 3), grid(4, 4), tetrahedron()}) {
    const std::vector<int> ok = run_sequence(mesh, {seed++, 1500, weights});
    CHECK(ok[int(Op::Flip)] > 0);
    CHECK(ok[int(Op::Split)] > 0);
    CHECK(ok[int(Op::Collapse)] > 0);
  }
}

// Every committed scene: real meshes with irregular valences, sharp features, a boundary,
// genus up to 9 and, in double-torus-example, polygons. Full validation after each step
// costs O(mesh), so the larger scenes (4k-6k faces) run fewer steps. The core runs use
// only A1's required operations, so '~[extra]' runs them without the extra credit.
namespace {
const std::vector<int> kCoreWeights{3, 3, 3, 0, 1, 0, 0};
const std::vector<int> kEveryWeight{3, 3, 3, 1, 1, 1, 1};

void run_scenes(std::initializer_list<std::pair<const char*, int>> scenes, std::uint64_t seed,
                const std::vector<int>& weights) {
  for (const auto& [name, steps] : scenes) {
    INFO("scene " << name);
    const Mesh mesh = read_mesh(std::string(DGP_SOURCE_DIR) + "/scenes/" + name + ".off").mesh;
    const std::vector<int> ok = run_sequence(mesh, {seed++, steps, weights});
    CHECK(ok[int(Op::Flip)] > 0);
    CHECK(ok[int(Op::Split)] > 0);
    CHECK(ok[int(Op::Collapse)] > 0);
  }
}
}  // namespace

TEST_CASE("random sequences on the small scenes", "[A1][random][scenes]") {
  run_scenes({{"nefertiti", 1500}, {"rotor", 1500}, {"double-torus-example", 1500}}, 401,
             kCoreWeights);
}

TEST_CASE("random sequences on the large scenes", "[A1][random][scenes]") {
  run_scenes({{"blobby", 300}, {"cow", 300}, {"couplingdown", 300}}, 411, kCoreWeights);
}

TEST_CASE("random sequences of every operation on the scenes", "[A1][random][scenes][extra]") {
  run_scenes({{"nefertiti", 1500}, {"rotor", 1500}, {"double-torus-example", 1500}}, 421,
             kEveryWeight);
  run_scenes({{"blobby", 300}, {"cow", 300}, {"couplingdown", 300}}, 431, kEveryWeight);
}

// ---------------------------------------------------------------------------------------
// The track tables

TEST_CASE("track tables: lookup by name and completeness", "[A1][track]") {
  CHECK_THROWS_AS(track_named("teacher"), InvalidInput);
  for (const char* name : {"student", "reference"}) {
    const std::vector<std::string_view> linked = linked_tracks();
    if (std::find(linked.begin(), linked.end(), name) == linked.end()) {
      CHECK_THROWS_WITH(track_named(name), Catch::Contains("is not linked into this program"));
      continue;
    }
    const Track& track = track_named(name);
    CHECK(track.name == name);
#define DGP_CHECK_MEMBER(Type, function, ...) CHECK(track.function != nullptr);
    DGP_ASSIGNMENT_FUNCTIONS(DGP_CHECK_MEMBER)
#undef DGP_CHECK_MEMBER
  }
  CHECK_NOTHROW(ops());
}
