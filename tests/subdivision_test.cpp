// Protects the A2 subdivision schemes (handout A2) and the framework operations they are
// built from (Ops::insert_vertex, Ops::quadrangulate): element counts, positions computed
// by hand, valid results, the refusals that leave the mesh untouched, and journals whose
// steps replay.
#include "assignment/subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "assignment/ops.h"
#include "fixtures.h"
#include "mesh/validate.h"

using namespace dgp;
using dgp::test::from_faces;
using dgp::test::NamedMesh;

namespace {

constexpr double kTolerance = 1e-12;

const Track& track() { return track_named(DGP_TEST_TRACK); }

struct Counts {
  std::size_t v, e, f;
  bool operator==(const Counts&) const = default;
};
Counts counts(const Mesh& m) { return {m.n_vertices(), m.n_edges(), m.n_faces()}; }

std::size_t sum_of_degrees(Mesh& mesh) {
  std::size_t sum = 0;
  for (Face f : mesh.faces()) sum += std::size_t(f.degree());
  return sum;
}

void linear(Mesh& mesh, int levels = 1) {
  Ops ops(mesh, {.track = &track()});
  track().linear_subdivide(ops, {.levels = levels});
}
void catmull_clark(Mesh& mesh, int levels = 1) {
  Ops ops(mesh, {.track = &track()});
  track().catmull_clark_subdivide(ops, {.levels = levels});
}
void loop(Mesh& mesh, LoopOptions options = {}) {
  Ops ops(mesh, {.track = &track()});
  track().loop_subdivide(ops, options);
}

// Same records, same slot counts, same positions, bit for bit.
bool identical(const Mesh& a, const Mesh& b) {
  if (a.vertex_slots() != b.vertex_slots() || a.edge_slots() != b.edge_slots() ||
      a.face_slots() != b.face_slots())
    return false;
  for (Index h = 0; h < a.halfedge_slots(); ++h)
    if (!(a.halfedge_record(h) == b.halfedge_record(h))) return false;
  for (Index v = 0; v < a.vertex_slots(); ++v)
    if (a.vertex_halfedge(v) != b.vertex_halfedge(v) ||
        std::memcmp(&a.vertex_position(v), &b.vertex_position(v), sizeof(glm::dvec3)) != 0)
      return false;
  for (Index f = 0; f < a.face_slots(); ++f)
    if (a.face_halfedge(f) != b.face_halfedge(f)) return false;
  return true;
}

// The neighbours of v that existed before the level (index below old_vertices), sorted.
// After one level an edge point's old neighbours are the ends of its edge, and a face
// point (Catmull-Clark, linear) has none.
std::vector<Index> old_neighbours(Vertex v, std::size_t old_vertices) {
  std::vector<Index> result;
  for (Vertex w : v.neighbors())
    if (w.index() < old_vertices) result.push_back(w.index());
  std::sort(result.begin(), result.end());
  return result;
}

std::string text(const glm::dvec3& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
}

void check_near(const glm::dvec3& actual, const glm::dvec3& expected) {
  INFO("actual " << text(actual) << ", expected " << text(expected));
  CHECK(glm::length(actual - expected) < kTolerance);
}

int valence_count(Mesh& mesh, int valence) {
  int n = 0;
  for (Vertex v : mesh.vertices()) n += v.degree() == valence;
  return n;
}

// The two-quad strip of the handout's boundary examples, all of whose vertices are on the
// boundary: b0 b1 b2 along y = 0 (b1 raised to z = 1), t0 t1 t2 along y = 1.
//   t0(0,1,0) -- t1(1,1,0) -- t2(2,1,0)
//   b0(0,0,0) -- b1(1,0,1) -- b2(2,0,0)
enum StripVertex : Index { b0, b1, b2, t0, t1, t2 };
std::vector<glm::dvec3> strip_positions() {
  return {{0, 0, 0}, {1, 0, 1}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
}
Mesh quad_strip() { return from_faces(strip_positions(), {{b0, b1, t1, t0}, {b1, b2, t2, t1}}); }
Mesh triangle_strip() {
  return from_faces(strip_positions(), {{b0, b1, t1}, {b0, t1, t0}, {b1, b2, t2}, {b1, t2, t1}});
}

// disk(2, 12) with its centre (vertex 0, valence 12) lifted to z = 1: a cone whose apex's
// ring sums to zero, so each rule's apex position is a number.
Mesh cone12() {
  Mesh mesh = disk(2, 12);
  mesh.vertex(0).set_position({0, 0, 1});
  return mesh;
}

// The position of the new vertex whose old neighbours are exactly {a, b}.
glm::dvec3 edge_point(Mesh& mesh, std::size_t old_vertices, Index a, Index b) {
  const std::vector<Index> ends = {std::min(a, b), std::max(a, b)};
  for (Index i = Index(old_vertices); i < mesh.vertex_slots(); ++i)
    if (old_neighbours(mesh.vertex(i), old_vertices) == ends) return mesh.vertex(i).position();
  FAIL("no edge point between v" << a << " and v" << b);
  return {};
}

}  // namespace

TEST_CASE("each scheme's element counts per level", "[subdivision][counts]") {
  std::vector<NamedMesh> meshes = test::all_meshes();
  meshes.push_back({"cone12", cone12()});
  for (NamedMesh& m : meshes) {
    INFO(m.name);
    const Counts before = counts(m.mesh);
    const std::size_t corners = sum_of_degrees(m.mesh);
    const Counts quads = {before.v + before.e + before.f, 2 * before.e + corners, corners};
    SECTION("linear and Catmull-Clark: V + E + F, 2E + sum deg f, sum deg f, all quads") {
      for (bool smooth : {false, true}) {
        Mesh mesh = m.mesh;
        smooth ? catmull_clark(mesh) : linear(mesh);
        CHECK(counts(mesh) == quads);
        CHECK(validate(mesh).ok());
        for (Face f : mesh.faces()) CHECK(f.degree() == 4);
      }
    }
    SECTION("two levels of Catmull-Clark: the quad formula twice") {
      Mesh mesh = m.mesh;
      catmull_clark(mesh, 2);
      const Counts second = {quads.v + quads.e + quads.f, 2 * quads.e + 4 * quads.f, 4 * quads.f};
      CHECK(counts(mesh) == second);
      CHECK(validate(mesh).ok());
    }
    if (sum_of_degrees(m.mesh) != 3 * before.f) continue;
    SECTION("Loop: V + E, 2E + 3F, 4F, all triangles; old valences kept, new ones 6 (4)") {
      Mesh mesh = m.mesh;
      loop(mesh);
      CHECK(counts(mesh) == Counts{before.v + before.e, 2 * before.e + 3 * before.f, 4 * before.f});
      CHECK(validate(mesh).ok());
      for (Face f : mesh.faces()) CHECK(f.is_triangle());
      for (Vertex v : mesh.vertices()) {
        if (v.index() < before.v) {
          CHECK(v.degree() == m.mesh.vertex(v.index()).degree());
        } else {
          CHECK(v.degree() == (v.is_boundary() ? 4 : 6));
          CHECK(old_neighbours(v, before.v).size() == 2);  // the ends of its edge
        }
      }
    }
  }
}

TEST_CASE("Loop positions by hand", "[subdivision][loop][positions]") {
  SECTION("tetrahedron (valence 3, centroid at the origin): v/4 and (a + b)/4, both weights") {
    // u = 3/16 for n = 3 under either weights: v' = 7/16 v + 3/16 (-v) = v/4;
    // e' = 3/8 (a + b) + 1/8 (c + d) = 3/8 (a + b) - 1/8 (a + b) = (a + b)/4.
    for (LoopWeights weights : {LoopWeights::warren, LoopWeights::loop}) {
      const Mesh before = tetrahedron();
      Mesh mesh = before;
      loop(mesh, {.weights = weights});
      for (Index v = 0; v < 4; ++v)
        check_near(mesh.vertex(v).position(), before.vertex(v).position() / 4.0);
      for (Edge e : before.edges()) {
        const Index a = e.v0().index(), b = e.v1().index();
        check_near(edge_point(mesh, 4, a, b),
                   (before.vertex(a).position() + before.vertex(b).position()) / 4.0);
      }
    }
  }
  SECTION("a vertex of valence 12: Warren's u = 1/32, Loop's beta differs") {
    // Apex (0,0,1), ring in z = 0 summing to 0: apex' = (1 - 12u) (0,0,1).
    Mesh warren = cone12();
    loop(warren);
    check_near(warren.vertex(0).position(), {0, 0, 1 - 12.0 / 32.0});
    Mesh original = cone12();
    loop(original, {.weights = LoopWeights::loop});
    const double c = 3.0 / 8.0 + std::cos(2 * std::numbers::pi / 12) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / 12.0;  // 0.0229267
    check_near(original.vertex(0).position(), {0, 0, 1 - 12 * beta});
    CHECK(std::abs(beta - 1.0 / 32.0) > 1e-3);  // the option changes something
  }
  SECTION("boundary strip: 1/8, 3/4, 1/8 along the boundary, boundary edges at midpoints") {
    Mesh mesh = triangle_strip();
    loop(mesh);
    check_near(mesh.vertex(b0).position(), {0.125, 0.125, 0.125});  // neighbours b1, t0
    check_near(mesh.vertex(b1).position(), {1, 0, 0.75});           // neighbours b0, b2
    check_near(mesh.vertex(t1).position(), {1, 1, 0});
    check_near(edge_point(mesh, 6, b0, b1), {0.5, 0, 0.5});
    // Interior edges: 3/8, 3/8 of the ends, 1/8, 1/8 of the opposite corners.
    check_near(edge_point(mesh, 6, b0, t1), {0.5, 0.5, 0.125});  // opposite b1, t0
    check_near(edge_point(mesh, 6, b1, t1), {1, 0.5, 0.375});    // opposite b0, t2
    check_near(edge_point(mesh, 6, b1, t2), {1.5, 0.5, 0.375});  // opposite b2, t1
  }
  SECTION("fixed_boundary keeps the boundary vertices where they are") {
    Mesh mesh = triangle_strip();
    loop(mesh, {.fixed_boundary = true});
    for (Index v = 0; v < 6; ++v) check_near(mesh.vertex(v).position(), strip_positions()[v]);
    check_near(edge_point(mesh, 6, b1, t1), {1, 0.5, 0.375});
  }
}

TEST_CASE("Catmull-Clark and linear positions by hand", "[subdivision][catmull-clark][positions]") {
  SECTION("cube [-1/2, 1/2]^3: corners 5/9 of the way, edge and face points") {
    // Corner s = (1,1,1)/2, n = 3: Q = (1,1,1)/6 (face centres), R = (1,1,1)/3 (edge
    // midpoints), (Q + 2R)/3 = 5/18 (1,1,1). Edge (1,1,1)/2 - (1,1,-1)/2: (ends + the two
    // face centres (1,0,0)/2, (0,1,0)/2) / 4 = (3/8, 3/8, 0).
    const Mesh before = cube();
    Mesh mesh = before;
    catmull_clark(mesh);
    for (Index v = 0; v < 8; ++v)
      check_near(mesh.vertex(v).position(), before.vertex(v).position() * (5.0 / 9.0));
    for (Edge e : before.edges()) {
      const glm::dvec3 a = e.v0().position(), b = e.v1().position();
      const glm::dvec3 mid = 0.5 * (a + b);  // two coordinates +-1/2, one 0
      check_near(edge_point(mesh, 8, e.v0().index(), e.v1().index()), 0.75 * mid);
    }
    int face_points = 0;
    for (Index i = 8; i < mesh.vertex_slots(); ++i) {
      const Vertex z = mesh.vertex(i);
      if (!old_neighbours(z, 8).empty()) continue;
      ++face_points;
      const glm::dvec3 p = z.position();  // a face centre: one coordinate +-1/2, two 0
      CHECK(std::abs(std::abs(p.x) + std::abs(p.y) + std::abs(p.z) - 0.5) < kTolerance);
      CHECK(std::abs(p.x * p.y) + std::abs(p.y * p.z) + std::abs(p.z * p.x) < kTolerance);
    }
    CHECK(face_points == 6);
  }
  SECTION("tetrahedron (valence 3, triangles): 7v/27, (a + b)/3, -d/3") {
    // Face abc's point is (a+b+c)/3 = -d/3. Edge ab: (a + b - c/3 - d/3)/4 = (a + b)/3.
    // Vertex a: Q = a/9, R = a/3, (Q + 2R)/3 = 7a/27.
    const Mesh before = tetrahedron();
    Mesh mesh = before;
    catmull_clark(mesh);
    for (Index v = 0; v < 4; ++v)
      check_near(mesh.vertex(v).position(), before.vertex(v).position() * (7.0 / 27.0));
    for (Edge e : before.edges())
      check_near(edge_point(mesh, 4, e.v0().index(), e.v1().index()),
                 (e.v0().position() + e.v1().position()) / 3.0);
  }
  SECTION("a vertex of valence 12: (Q + 2R + 9S)/12 = 31/36 of the apex height") {
    // Q = (0,0,1/3) (triangle centroids), R = (0,0,1/2), S = (0,0,1).
    Mesh mesh = cone12();
    catmull_clark(mesh);
    check_near(mesh.vertex(0).position(), {0, 0, 31.0 / 36.0});
  }
  SECTION("boundary strip: boundary rule, boundary edge midpoints, interior edge") {
    // Face points (1/2, 1/2, 1/4) and (3/2, 1/2, 1/4); edge b1-t1: (b1 + t1 + both)/4.
    Mesh mesh = quad_strip();
    catmull_clark(mesh);
    check_near(mesh.vertex(b0).position(), {0.125, 0.125, 0.125});
    check_near(mesh.vertex(b1).position(), {1, 0, 0.75});
    check_near(mesh.vertex(t1).position(), {1, 1, 0});
    check_near(edge_point(mesh, 6, b0, b1), {0.5, 0, 0.5});
    check_near(edge_point(mesh, 6, b1, t1), {1, 0.5, 0.375});
  }
  SECTION("linear: old vertices stay, midpoints, centroids") {
    for (Mesh before : {quad_strip(), cube(), cone12()}) {
      Mesh mesh = before;
      linear(mesh);
      const std::size_t old = before.n_vertices();
      for (Index v = 0; v < old; ++v)
        CHECK(mesh.vertex(v).position() == before.vertex(v).position());
      for (Edge e : before.edges())
        check_near(edge_point(mesh, old, e.v0().index(), e.v1().index()),
                   0.5 * (e.v0().position() + e.v1().position()));
    }
    Mesh mesh = quad_strip();
    linear(mesh);
    int centroids = 0;
    for (Vertex z : mesh.vertices())
      if (z.index() >= 6 && old_neighbours(z, 6).empty())
        centroids += glm::length(z.position() - glm::dvec3(0.5, 0.5, 0.25)) < kTolerance ||
                     glm::length(z.position() - glm::dvec3(1.5, 0.5, 0.25)) < kTolerance;
    CHECK(centroids == 2);
  }
}

TEST_CASE("Catmull-Clark of a cube: 8 vertices of valence 3, all others 4",
          "[subdivision][catmull-clark]") {
  Mesh mesh = cube();
  catmull_clark(mesh, 3);
  CHECK(validate(mesh).ok());
  CHECK(valence_count(mesh, 3) == 8);
  CHECK(valence_count(mesh, 4) == int(mesh.n_vertices()) - 8);
}

TEST_CASE("Loop on an icosphere converges: the largest move falls at each level",
          "[subdivision][loop]") {
  for (LoopWeights weights : {LoopWeights::warren, LoopWeights::loop}) {
    INFO("weights " << enum_names(weights)[std::size_t(weights)]);
    Mesh mesh = icosphere(0);
    double previous = std::numeric_limits<double>::infinity();
    for (int level = 1; level <= 4; ++level) {
      const std::vector<glm::dvec3> before = mesh.positions();
      loop(mesh, {.weights = weights});
      double largest = 0;
      for (Index v = 0; v < before.size(); ++v)
        largest = std::max(largest, glm::length(mesh.vertex(v).position() - before[v]));
      INFO("level " << level << ": largest move " << largest);
      CHECK(largest < previous);
      CHECK(largest > 0);
      previous = largest;
    }
  }
}

TEST_CASE("bad input is refused before the mesh changes", "[subdivision][refusals]") {
  auto refuses_unchanged = [](Mesh mesh, auto run, const std::string& words) {
    const Mesh before = mesh;
    CHECK_THROWS_WITH(run(mesh), Catch::Contains(words));
    CHECK(identical(mesh, before));
  };
  auto run_loop = [](Mesh& m) { loop(m); };
  auto run_cc = [](Mesh& m) { catmull_clark(m); };
  auto run_linear = [](Mesh& m) { linear(m); };
  SECTION("Loop refuses a quad mesh and leaves it bit for bit unchanged") {
    Mesh mesh = cube();
    const Mesh before = mesh;
    CHECK_THROWS_AS(loop(mesh), InvalidInput);
    CHECK(identical(mesh, before));
    refuses_unchanged(cube(), run_loop, "triangle meshes only");
    refuses_unchanged(uv_sphere(6, 4), run_loop, "corners");
  }
  SECTION("Loop refuses a pillow, whose edges cannot be split") {
    refuses_unchanged(from_faces({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {1, 0, 2}}),
                      run_loop, "pillow");
  }
  SECTION("every scheme refuses an empty mesh and an isolated vertex") {
    Mesh isolated = test::single_triangle();
    isolated.new_vertex({5, 5, 5});
    Mesh no_faces;
    no_faces.new_vertex({0, 0, 0});
    for (auto run : {+run_loop, +run_cc, +run_linear}) {
      refuses_unchanged(Mesh(), run, "empty");
      refuses_unchanged(no_faces, run, "empty");
      refuses_unchanged(isolated, run, "v3 is isolated");
    }
  }
  SECTION("levels outside 1..6 are refused") {
    for (int levels : {0, -1, 7}) {
      Mesh mesh = tetrahedron();
      const Mesh before = mesh;
      Ops ops(mesh, {.track = &track()});
      CHECK_THROWS_WITH(track().loop_subdivide(ops, {.levels = levels}), Catch::Contains("levels"));
      CHECK_THROWS_WITH(track().catmull_clark_subdivide(ops, {.levels = levels}),
                        Catch::Contains("levels"));
      CHECK_THROWS_WITH(track().linear_subdivide(ops, {.levels = levels}),
                        Catch::Contains("levels"));
      CHECK(identical(mesh, before));
    }
  }
}

TEST_CASE("each scheme in checked mode with a journal: phases, one position step, replay",
          "[subdivision][journal]") {
  const std::uint64_t seed = GENERATE(3u, 11u);
  INFO("jitter seed " << seed);
  struct Case {
    std::string name;
    Mesh mesh;
    std::vector<std::string> phases;
  };
  std::vector<Case> cases;
  const std::vector<std::string> quad_phases = {"insert edge points", "quadrangulate faces"};
  std::vector<std::string> cc_phases = quad_phases;
  cc_phases.push_back("new positions");
  cases.push_back({"loop",
                   test::jittered(disk(2, 5), 0.2, seed),
                   {"split edges", "flip new edges", "new positions"}});
  cases.push_back({"catmull_clark", test::jittered(uv_sphere(5, 3), 0.2, seed), cc_phases});
  cases.push_back({"linear", test::jittered(grid(2, 2, false), 0.2, seed), quad_phases});
  for (Case& c : cases) {
    INFO(c.name);
    const Mesh original = c.mesh;
    Journal journal(c.mesh);
    {
      Ops ops(c.mesh, {.track = &track(), .journal = &journal, .checked = true});
      if (c.name == "loop") track().loop_subdivide(ops, {.levels = 2});
      if (c.name == "catmull_clark") track().catmull_clark_subdivide(ops, {.levels = 2});
      if (c.name == "linear") track().linear_subdivide(ops, {.levels = 2});
    }
    CHECK(validate(c.mesh).ok());
    const Mesh result = c.mesh;
    std::vector<std::string> phases;
    int iterations = 0, position_steps = 0;
    for (std::size_t k = 1; k <= journal.size(); ++k) {
      const Step& step = *journal.step(k);
      CHECK(step.status != StepStatus::Invalid);
      if (step.kind == StepKind::Phase) phases.push_back(step.label);
      if (step.kind == StepKind::Iteration) ++iterations;
      if (step.kind == StepKind::Explicit) {
        CHECK(step.label == "new positions");
        ++position_steps;
      }
      if (step.kind == StepKind::Operation) CHECK(step.status == StepStatus::Valid);
    }
    std::vector<std::string> expected = c.phases;
    expected.insert(expected.end(), c.phases.begin(), c.phases.end());
    CHECK(phases == expected);
    CHECK(iterations == 2);
    CHECK(position_steps == (c.name == "linear" ? 0 : 2));
    journal.seek(0);
    CHECK(identical(c.mesh, original));
    journal.seek(journal.size());
    CHECK(identical(c.mesh, result));
  }
}

TEST_CASE("insert_vertex: a corner on both faces, no face cut", "[subdivision][framework]") {
  SECTION("interior edge of a triangle mesh, checked, with a journal") {
    Mesh mesh = tetrahedron();
    Journal journal(mesh);
    Ops ops(mesh, {.track = &track(), .journal = &journal, .checked = true});
    const Edge e = mesh.edge(0);
    const Halfedge h = e.halfedge(), t = h.twin();
    const Face f = h.face(), g = t.face();
    const Vertex a = h.vertex(), b = t.vertex();
    const Index f_origin = f.halfedge().vertex().index(), g_origin = g.halfedge().vertex().index();
    const Vertex m = ops.insert_vertex(e, "test");
    CHECK(counts(mesh) == Counts{5, 7, 4});
    CHECK(f.degree() == 4);
    CHECK(g.degree() == 4);
    CHECK(h.vertex() == a);
    CHECK(h.tip() == m);
    CHECK(m.degree() == 2);
    check_near(m.position(), 0.5 * (a.position() + b.position()));
    CHECK(f.halfedge().vertex().index() == f_origin);  // faces keep their start corner
    CHECK(g.halfedge().vertex().index() == g_origin);
    CHECK(validate(mesh).ok());
    REQUIRE(journal.size() == 1);
    CHECK(journal.step(1)->label == "insert e0 (test)");
    CHECK(journal.step(1)->status == StepStatus::Valid);
  }
  SECTION("boundary edge: m stores its outgoing boundary halfedge") {
    // Both orientations, so that h is the boundary halfedge of some edges, t of others.
    for (std::vector<Index> corners : {std::vector<Index>{0, 1, 2}, std::vector<Index>{0, 2, 1}}) {
      for (Index i = 0; i < 3; ++i) {
        Mesh mesh = from_faces({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {corners});
        Ops ops(mesh, {.track = &track(), .checked = true});
        const Vertex m = ops.insert_vertex(mesh.edge(i));
        CHECK(m.is_boundary());
        CHECK(mesh.face(0).degree() == 4);
        CHECK(validate(mesh).ok());
      }
    }
  }
}

TEST_CASE("quadrangulate: n quads around the centroid of the old corners",
          "[subdivision][framework]") {
  SECTION("a split pentagon becomes 5 quads") {
    std::vector<glm::dvec3> corners;
    for (int i = 0; i < 5; ++i) {
      const double angle = 2 * std::numbers::pi * i / 5;
      corners.push_back({std::cos(angle), std::sin(angle), 0.1 * i});
    }
    Mesh mesh = from_faces(corners, {{0, 1, 2, 3, 4}});
    Ops ops(mesh, {.track = &track(), .checked = true});
    for (Index i = 0; i < 5; ++i) ops.insert_vertex(mesh.edge(i));
    const Vertex z = ops.quadrangulate(mesh.face(0));
    CHECK(counts(mesh) == Counts{11, 15, 5});
    CHECK(z.degree() == 5);
    glm::dvec3 centroid(0.0);
    for (const glm::dvec3& p : corners) centroid += p / 5.0;
    check_near(z.position(), centroid);
    for (Face f : mesh.faces()) {
      CHECK(f.degree() == 4);
      CHECK(f.halfedge().vertex().index() < 5);  // each quad starts at its old corner
    }
    CHECK(validate(mesh).ok());
  }
  SECTION("a face whose edges were not all split is refused, the mesh unchanged") {
    Mesh mesh = cube();
    Ops ops(mesh, {.track = &track(), .checked = true});
    const Mesh unsplit = mesh;
    CHECK_THROWS_AS(ops.quadrangulate(mesh.face(0)), InvalidInput);  // degree 4
    CHECK(identical(mesh, unsplit));
    ops.insert_vertex(mesh.face(0).halfedge().edge());
    const Mesh one_split = mesh;
    CHECK_THROWS_WITH(ops.quadrangulate(mesh.face(0)), Catch::Contains("5 corners"));
    CHECK(identical(mesh, one_split));
    CHECK_THROWS_AS(ops.quadrangulate(Face()), InvalidHandle);
  }
}

TEST_CASE("each scheme skips erased elements a mesh still holds", "[subdivision][garbage]") {
  Mesh base = icosphere(1);
  base.erase(base.new_vertex({2, 0, 0}));  // an erased slot among the vertices
  REQUIRE(base.has_garbage());
  const Counts before = counts(base);
  for (int scheme = 0; scheme < 3; ++scheme) {
    INFO("scheme " << scheme << " (0 linear, 1 Catmull-Clark, 2 Loop)");
    Mesh mesh = base;
    if (scheme == 0) linear(mesh);
    if (scheme == 1) catmull_clark(mesh);
    if (scheme == 2) loop(mesh);
    CHECK(validate(mesh).ok());
    const Counts expected =
        scheme == 2
            ? Counts{before.v + before.e, 2 * before.e + 3 * before.f, 4 * before.f}
            : Counts{before.v + before.e + before.f, 2 * before.e + 3 * before.f, 3 * before.f};
    CHECK(counts(mesh) == expected);
  }
}
