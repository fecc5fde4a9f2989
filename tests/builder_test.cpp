// Protects the builder (soup -> mesh) and to_soup (mesh -> soup): valid soups build with
// the right counts and the mesh invariants, the round trip is exact (positions, face order,
// cyclic order and starting corner), every kind of bad soup is rejected with its kind and
// face, and isolated vertices are kept or dropped as asked. Random soups: builder_fuzz_test.cpp.
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "builder_soups.h"

using namespace dgp;
using namespace dgp::builder_test;

namespace {

std::vector<BuildProblemKind> kinds(const std::vector<BuildProblem>& problems) {
  std::vector<BuildProblemKind> k;
  for (const auto& p : problems) k.push_back(p.kind);
  return k;
}

// The single problem of a soup that has exactly one, checked both ways.
BuildProblem only_problem(const PolygonSoup& soup) {
  const auto problems = check_soup(soup);
  REQUIRE(problems.size() == 1);
  try {
    build_mesh(soup);
    FAIL("build_mesh accepted a bad soup");
  } catch (const BuildError& e) {
    CHECK(e.total() == 1);
    CHECK(std::string(e.what()) == "build_mesh: " + problems.front().message);
  }
  INFO(problems.front().message);
  return problems.front();
}

}  // namespace

// ---------------------------------------------------------------------------------------

TEST_CASE("valid soups build with the right counts and round trip exactly", "[builder]") {
  struct Case {
    const char* name;
    PolygonSoup soup;
    std::size_t v, e, f, loops;
  };
  const PolygonSoup pentagon = from_faces(5, {{0, 1, 2, 3, 4}});
  const PolygonSoup full = grid(3, 3);
  PolygonSoup holed;  // the 3x3 grid without its middle quad
  holed.positions = full.positions;
  for (std::size_t f = 0; f < full.n_faces(); ++f)
    if (f != 4) holed.add_face(full.face(f));
  // A pentagonal prism: two pentagons and five quads, closed.
  const PolygonSoup prism = from_faces(10, {{4, 3, 2, 1, 0},
                                            {5, 6, 7, 8, 9},
                                            {0, 1, 6, 5},
                                            {1, 2, 7, 6},
                                            {2, 3, 8, 7},
                                            {3, 4, 9, 8},
                                            {4, 0, 5, 9}});
  const std::vector<Case> cases = {
      {"tetrahedron", tetrahedron(), 4, 6, 4, 0},
      {"single triangle", from_faces(3, {{0, 1, 2}}), 3, 3, 1, 1},
      {"pentagon", pentagon, 5, 5, 1, 1},
      {"quad grid", grid(4, 3), 20, 31, 12, 1},
      {"triangle grid", grid(3, 2, true), 12, 23, 12, 1},
      {"grid with a hole", holed, 16, 24, 8, 2},
      {"pentagonal prism", prism, 10, 15, 7, 0},
      {"two components", disjoint_union(tetrahedron(), grid(2, 2)), 13, 18, 8, 1},
      {"three components", disjoint_union(disjoint_union(pentagon, prism), tetrahedron()), 19, 26,
       12, 1},
      {"empty soup", PolygonSoup{}, 0, 0, 0, 0},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    REQUIRE(check_soup(c.soup).empty());
    const BuildResult result = build_mesh(c.soup);
    const Mesh& m = result.mesh;
    require_valid(m);
    CHECK(m.n_vertices() == c.v);
    CHECK(m.n_edges() == c.e);
    CHECK(m.n_faces() == c.f);
    CHECK(m.boundary_loops().size() == c.loops);
    CHECK(result.dropped_isolated == 0);
    std::vector<Index> identity(c.v);
    std::iota(identity.begin(), identity.end(), Index(0));
    CHECK(result.vertex_map == identity);
    // Soup face i is mesh face i, starting at its first corner, positions bit for bit.
    CHECK(to_soup(m) == c.soup);
    CHECK(to_soup(mesh_from_soup(c.soup)) == c.soup);
  }
}

TEST_CASE("the mesh follows the builder's layout contract", "[builder]") {
  const PolygonSoup soup = grid(3, 2);
  Mesh m = mesh_from_soup(soup);
  require_valid(m);
  SECTION("face f's halfedge runs from its first soup corner to its second") {
    for (Face f : m.faces()) {
      const auto corners = soup.face(f.index());
      CHECK(f.halfedge().vertex().index() == corners[0]);
      CHECK(f.halfedge().tip().index() == corners[1]);
      CHECK(std::size_t(f.degree()) == corners.size());
    }
  }
  SECTION("boundary vertices store their outgoing boundary halfedge") {
    std::size_t n_boundary = 0;
    for (Vertex v : m.vertices()) {
      bool is_on_boundary = false;
      for (Halfedge h : v.outgoing()) is_on_boundary |= h.is_boundary();
      CHECK(v.is_boundary() == is_on_boundary);
      if (is_on_boundary) CHECK(v.halfedge().is_boundary());
      n_boundary += is_on_boundary;
    }
    CHECK(n_boundary == 10);  // a 3x2 grid: only the 2 middle vertices are interior
  }
  SECTION("boundary halfedges are linked by next into loops") {
    for (Halfedge h : m.halfedges()) {
      if (!h.is_boundary()) continue;
      CHECK(h.next().is_boundary());
      CHECK(h.next().vertex() == h.tip());
    }
    const auto loops = m.boundary_loops();
    REQUIRE(loops.size() == 1);
    int n = 0;
    for (Halfedge h : LoopRange(loops.front())) n += h.is_boundary();
    CHECK(n == 10);
  }
  SECTION("Euler characteristic of a disc") { CHECK(euler(m) == 1); }
}

TEST_CASE("each kind of bad soup is rejected with its kind and face", "[builder][problems]") {
  SECTION("index out of range") {
    const BuildProblem p = only_problem(from_faces(4, {{0, 1, 2}, {0, 2, 99}}));
    CHECK(p.kind == BuildProblemKind::IndexOutOfRange);
    CHECK(p.face == 1);
    CHECK(p.message == "face 1: corner 2 names vertex 99 but the soup has 4 vertices");
  }
  SECTION("repeated vertex") {
    const BuildProblem p = only_problem(from_faces(4, {{0, 1, 2}, {0, 2, 3, 2}}));
    CHECK(p.kind == BuildProblemKind::RepeatedVertex);
    CHECK(p.face == 1);
    CHECK(p.vertex == 2);
  }
  SECTION("repeated vertex in a large face") {
    std::vector<Index> big(20);
    std::iota(big.begin(), big.end(), Index(0));
    big[17] = 4;
    const BuildProblem p = only_problem(from_faces(20, {big}));
    CHECK(p.kind == BuildProblemKind::RepeatedVertex);
    CHECK(p.message == "face 0: vertex 4 is repeated (corners 4 and 17)");
  }
  SECTION("too few vertices") {
    const BuildProblem p = only_problem(from_faces(4, {{0, 1, 2}, {2, 1}}));
    CHECK(p.kind == BuildProblemKind::TooFewVertices);
    CHECK(p.face == 1);
    const auto empty_face = check_soup(from_faces(3, {{0, 1, 2}, {}}));
    CHECK(kinds(empty_face) == std::vector{BuildProblemKind::TooFewVertices});
  }
  SECTION("non-manifold edge, reported at the third face") {
    const BuildProblem p = only_problem(from_faces(5, {{0, 1, 2}, {1, 0, 3}, {4, 1, 0}}));
    CHECK(p.kind == BuildProblemKind::NonManifoldEdge);
    CHECK(p.face == 2);
    CHECK(p.message == "face 2: edge (1, 0) is shared by 3 faces (0, 1, 2)");
  }
  SECTION("inconsistent orientation, reported at the second face") {
    const BuildProblem p = only_problem(from_faces(4, {{0, 1, 2}, {0, 1, 3}}));
    CHECK(p.kind == BuildProblemKind::InconsistentOrientation);
    CHECK(p.face == 1);
  }
  SECTION("complex vertex: two triangles sharing only a vertex (open fans)") {
    const BuildProblem p = only_problem(from_faces(5, {{0, 1, 2}, {0, 3, 4}}));
    CHECK(p.kind == BuildProblemKind::ComplexVertex);
    CHECK(p.vertex == 0);
    CHECK(p.face == 1);
    CHECK(p.message.starts_with("vertex 0: faces around it form 2 separate fans (complex vertex)"));
  }
  SECTION("complex vertex: two cones touching at their tip (closed fans)") {
    const PolygonSoup soup = from_faces(
        9,
        {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {0, 5, 6}, {0, 6, 7}, {0, 7, 8}, {0, 8, 5}});
    const BuildProblem p = only_problem(soup);
    CHECK(p.kind == BuildProblemKind::ComplexVertex);
    CHECK(p.vertex == 0);
    CHECK(p.face == 4);
  }
  SECTION("complex vertex: two closed tetrahedra sharing a vertex") {
    PolygonSoup soup = disjoint_union(tetrahedron(), tetrahedron());
    for (Index& v : soup.corners) v = v == 4 ? 0 : v;  // glue vertex 4 onto vertex 0
    const BuildProblem p = only_problem(soup);
    CHECK(p.kind == BuildProblemKind::ComplexVertex);
    CHECK(p.vertex == 0);
    CHECK(p.message.starts_with("vertex 0: faces around it form 2 separate fans"));
  }
  SECTION("complex vertex: a closed cone plus a triangle at its tip, three fans") {
    const PolygonSoup soup = from_faces(9, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {0, 4, 5}, {0, 6, 7}});
    const BuildProblem p = only_problem(soup);
    CHECK(p.kind == BuildProblemKind::ComplexVertex);
    CHECK(p.face == 3);
    CHECK(p.message.starts_with("vertex 0: faces around it form 3 separate fans"));
  }
  SECTION("non-finite coordinate") {
    PolygonSoup soup = tetrahedron();
    soup.positions[2] = {kNaN, 0, 1};
    const BuildProblem p = only_problem(soup);
    CHECK(p.kind == BuildProblemKind::NonFiniteCoordinate);
    CHECK(p.vertex == 2);
    CHECK(p.face == kNoIndex);
    CHECK(p.message == "vertex 2: position is not finite (nan, 0, 1)");
    soup.positions[2] = {0, std::numeric_limits<double>::infinity(), 1};
    CHECK(kinds(check_soup(soup)) == std::vector{BuildProblemKind::NonFiniteCoordinate});
  }
}

TEST_CASE("a soup with several problems lists all of them", "[builder][problems]") {
  PolygonSoup soup = from_faces(12, {{0, 1, 2},     // fine
                                     {1, 0, 3},     // fine
                                     {2, 1, 40},    // index out of range
                                     {4, 5},        // too few
                                     {0, 1, 6},     // a third face on edge (0, 1)
                                     {7, 8, 9, 8},  // repeated vertex
                                     {9, 10, 11},   // fine
                                     {9, 10, 8}});  // runs along (9, 10) like face 6
  soup.positions[11] = {1, kNaN, 0};
  const auto problems = check_soup(soup);
  REQUIRE(problems.size() == 6);
  CHECK(kinds(problems) ==
        std::vector{BuildProblemKind::IndexOutOfRange, BuildProblemKind::TooFewVertices,
                    BuildProblemKind::NonManifoldEdge, BuildProblemKind::RepeatedVertex,
                    BuildProblemKind::InconsistentOrientation,
                    BuildProblemKind::NonFiniteCoordinate});
  CHECK(problems[0].face == 2);
  CHECK(problems[1].face == 3);
  CHECK(problems[2].face == 4);
  CHECK(problems[3].face == 5);
  CHECK(problems[4].face == 7);
  CHECK(problems[5].vertex == 11);
  try {
    build_mesh(soup);
    FAIL("build_mesh accepted a bad soup");
  } catch (const BuildError& e) {
    CHECK(e.total() == 6);
    CHECK(e.problems().size() == 6);
    CHECK(std::string(e.what()) == "build_mesh: " + problems[0].message + " (and 5 more problems)");
  }
  SECTION("the list is capped at max_problems but the total counts all") {
    PolygonSoup many = from_faces(3, {});
    for (Index f = 0; f < 10; ++f) many.add_face({0, 1, 3 + f});
    BuildOptions options;
    options.max_problems = 3;
    CHECK(check_soup(many, options).size() == 3);
    try {
      build_mesh(many, options);
      FAIL("build_mesh accepted a bad soup");
    } catch (const BuildError& e) {
      CHECK(e.total() == 10);
      CHECK(e.problems().size() == 3);
      CHECK(e.problems().front().face == 0);
      CHECK(std::string(e.what()).ends_with("(and 9 more problems)"));
    }
  }
}

TEST_CASE("a malformed soup container is rejected as invalid input", "[builder][problems]") {
  PolygonSoup soup = tetrahedron();
  SECTION("face_begin does not end at the corner count") { soup.face_begin.back() += 1; }
  SECTION("face_begin decreases") { std::swap(soup.face_begin[1], soup.face_begin[2]); }
  SECTION("face_begin is empty") { soup.face_begin.clear(); }
  CHECK_THROWS_AS(check_soup(soup), InvalidInput);
  CHECK_THROWS_AS(build_mesh(soup), InvalidInput);
}

TEST_CASE("isolated vertices are kept or dropped as asked", "[builder][isolated]") {
  PolygonSoup soup = from_faces(6, {{1, 3, 4}, {4, 3, 5}});  // vertices 0 and 2 unused
  SECTION("Keep (the default) keeps every soup vertex, in order") {
    const BuildResult r = build_mesh(soup);
    require_valid(r.mesh, true);
    CHECK(r.mesh.n_vertices() == 6);
    CHECK(r.dropped_isolated == 0);
    CHECK(r.vertex_map == std::vector<Index>{0, 1, 2, 3, 4, 5});
    CHECK(r.mesh.vertex(0).is_isolated());
    CHECK(r.mesh.vertex(2).is_isolated());
    CHECK(to_soup(r.mesh) == soup);
  }
  SECTION("Drop removes them, keeps the order of the others and reports the map") {
    BuildOptions options;
    options.isolated = IsolatedVertices::Drop;
    const BuildResult r = build_mesh(soup, options);
    require_valid(r.mesh);
    CHECK(r.mesh.n_vertices() == 4);
    CHECK(r.dropped_isolated == 2);
    CHECK(r.vertex_map == std::vector<Index>{kNoIndex, 0, kNoIndex, 1, 2, 3});
    const PolygonSoup back = to_soup(r.mesh);
    CHECK(back.corners == std::vector<Index>{0, 1, 2, 2, 1, 3});
    for (Index v = 0; v < 6; ++v)
      if (r.vertex_map[v] != kNoIndex) CHECK(back.positions[r.vertex_map[v]] == soup.positions[v]);
  }
  SECTION("a non-finite position matters only on a vertex that is kept") {
    soup.positions[2] = {kNaN, kNaN, kNaN};
    CHECK(kinds(check_soup(soup)) == std::vector{BuildProblemKind::NonFiniteCoordinate});
    BuildOptions options;
    options.isolated = IsolatedVertices::Drop;
    CHECK(check_soup(soup, options).empty());
    CHECK(build_mesh(soup, options).mesh.n_vertices() == 4);
  }
}

TEST_CASE("high valence stays linear", "[builder][scale]") {
  constexpr Index kRing = 20000;
  SECTION("a closed fan of 20000 triangles around one vertex (a cone)") {
    PolygonSoup soup = from_faces(kRing + 1, {});
    for (Index i = 0; i < kRing; ++i) soup.add_face({0, 1 + i, 1 + (i + 1) % kRing});
    const Mesh m = mesh_from_soup(soup);
    require_valid(m);
    CHECK(m.vertex(0).degree() == int(kRing));
    CHECK(m.boundary_loops().size() == 1);
    CHECK(to_soup(m) == soup);
  }
  SECTION("an edge shared by 20000 faces names a few of them") {
    PolygonSoup soup = from_faces(kRing + 2, {});
    for (Index i = 0; i < kRing; ++i) soup.add_face({0, 1, 2 + i});
    const auto problems = check_soup(soup);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].kind == BuildProblemKind::NonManifoldEdge);
    CHECK(problems[0].message ==
          "face 2: edge (0, 1) is shared by 20000 faces "
          "(0, 1, 2, 3, 4, 5, 6, 7, ...)");
  }
}

TEST_CASE("to_soup skips erased elements and refuses a broken mesh", "[builder][to_soup]") {
  const PolygonSoup tet = tetrahedron(), rest = grid(2, 2);
  Mesh m = mesh_from_soup(disjoint_union(tet, rest));
  SECTION("an erased component leaves the other, with packed indices") {
    // The tetrahedron's corners come first, so it owns faces 0-3, edges 0-5, vertices 0-3.
    for (Index f = 0; f < 4; ++f) m.erase(m.face(f));
    for (Index e = 0; e < 6; ++e) m.erase(m.edge(e));
    for (Index v = 0; v < 4; ++v) m.erase(m.vertex(v));
    CHECK(to_soup(m) == rest);
  }
  SECTION("a face cycle that never closes is a TopologyError, not a hang") {
    const Halfedge h = m.face(0).halfedge();
    h.next().next().set_next(h.next());
    CHECK_THROWS_AS(to_soup(m), TopologyError);
  }
}
