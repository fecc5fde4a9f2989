// Protects the validator's whole-mesh check: every invariant is named (with its element)
// when exactly that invariant is broken through the public API, and validate_local names it
// too given the touched element; valid meshes, with or without erased elements, pass; the
// report lists everything up to its cap. (validate_local_test.cpp: locality, fuzzing, the
// geometric tier, describe.)
#include <algorithm>
#include <limits>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fixtures.h"
#include "validate_test_support.h"

using namespace dgp;
using namespace dgp::validate_test;

TEST_CASE("valid meshes have no violations", "[validate]") {
  SECTION("closed, boundary and quad meshes built here") {
    for (Mesh m :
         {tetrahedron_mesh(), triangle_grid(), quad_grid(), raw_mesh(tetrahedron_soup())}) {
      const ValidationReport r = validate(m);
      INFO(r.summary());
      CHECK(r.ok());
      CHECK(r.total == 0);
      CHECK(r.violations.empty());
    }
  }
  SECTION("every shared fixture mesh") {
    for (test::NamedMesh& m : test::all_meshes()) {
      const ValidationReport r = validate(m.mesh);
      INFO(m.name << "\n" << r.summary());
      CHECK(r.total == 0);
      CHECK(validate_geometry(m.mesh).total == 0);
    }
  }
  SECTION("the full check, run because of one isolated vertex, finds nothing else") {
    // A valid mesh passes the fast predicate alone; an isolated vertex sends validate()
    // through the full, explaining passes, which must not flag anything valid.
    std::vector<test::NamedMesh> meshes = test::all_meshes();
    meshes.push_back({"tetrahedron with garbage", tetrahedron_with_garbage()});
    for (test::NamedMesh& m : meshes) {
      const Vertex v = m.mesh.new_vertex({0, 0, 0});
      const ValidationReport r = validate(m.mesh);
      INFO(m.name << "\n" << r.summary());
      CHECK(r.total == 1);
      CHECK(names(r, Invariant::IsolatedVertex, kV, v.index()));
    }
  }
  SECTION("erased elements before garbage collection, and after it") {
    Mesh m = tetrahedron_with_garbage();
    REQUIRE(m.has_garbage());
    CHECK(validate(m).total == 0);
    CHECK(validate_local(m, {{4, 7}, {12}, {6}, {4}}).total == 0);
    m.garbage_collection();
    CHECK(validate(m).total == 0);
    CHECK(m.n_faces() == 4);
  }
}

TEST_CASE("reports list every violation up to the cap and print one line each", "[validate]") {
  Violation v{kH, 80, Invariant::NextPrev, Severity::Error, "next(h80) = h81 but prev(h81) = h12"};
  CHECK(v.to_string() == "h80: next-prev: next(h80) = h81 but prev(h81) = h12");

  std::set<std::string> ids;
  const std::regex kebab("[a-z]+(-[a-z]+)*");
  for (int i = 0; i <= int(Invariant::FoldedFaces); ++i) {
    const std::string id = invariant_name(Invariant(i));
    CHECK(std::regex_match(id, kebab));
    ids.insert(id);
  }
  CHECK(ids.size() == 20);

  Mesh m = tetrahedron_mesh();
  for (int i = 0; i < 10; ++i) m.new_vertex({0, 0, 0});
  ValidationReport all = validate(m);
  CHECK(all.total == 10);
  CHECK(all.violations.size() == 10);
  CHECK(all.errors() == 10);
  ValidationReport capped = validate(m, {.allow_isolated_vertices = false, .max_violations = 3});
  CHECK(capped.total == 10);
  CHECK(capped.violations.size() == 3);
  CHECK_FALSE(capped.ok());
  const std::string summary = capped.summary();
  CHECK(std::count(summary.begin(), summary.end(), '\n') == 4);
  CHECK_THAT(summary,
             Catch::StartsWith("v4: isolated-vertex: ") && Catch::EndsWith("... and 7 more\n"));
  CHECK_FALSE(validate(m, {.allow_isolated_vertices = false, .max_violations = 0}).ok());
}

TEST_CASE("references: index-range, erased-reference, twin-erased", "[validate][invariant]") {
  Mesh m = tetrahedron_mesh();
  SECTION("a new edge's next and prev are unset") {
    const Halfedge h = m.new_edge(m.vertex(0), m.vertex(1));
    expect_named(m, Invariant::IndexRange, kH, h.index(), {.halfedges = {h.index()}});
    expect_named(m, Invariant::IndexRange, kH, h.twin().index(), {.edges = {h.edge().index()}});
  }
  SECTION("a new face has no halfedge") {
    const Face f = m.new_face();
    expect_named(m, Invariant::IndexRange, kF, f.index(), {.faces = {f.index()}}, true);
  }
  SECTION("a record pointing past the end of its array") {
    HalfedgeRecord r = m.halfedge_record(3);
    r.next = 999;
    m.restore_halfedge(3, r);
    expect_named(m, Invariant::IndexRange, kH, 3, {.halfedges = {3}});
    m.restore_vertex(2, 777, m.vertex_position(2));
    expect_named(m, Invariant::IndexRange, kV, 2, {.vertices = {2}});
  }
  SECTION("an erased face still named by its halfedges") {
    const Halfedge h = m.face(1).halfedge();
    m.erase(m.face(1));
    expect_named(m, Invariant::ErasedReference, kH, h.index(), {.halfedges = {h.index()}}, true);
  }
  SECTION("an erased vertex still the origin of its halfedges") {
    const Halfedge h = m.vertex(3).halfedge();
    m.erase(m.vertex(3));
    expect_named(m, Invariant::ErasedReference, kH, h.index(), {.edges = {h.edge().index()}}, true);
  }
  SECTION("an erased edge still linked from its neighbours") {
    const Halfedge h = m.halfedge(4), n = h.next();
    m.erase(m.edge(2));
    expect_named(m, Invariant::ErasedReference, kH, n.index(), {.edges = {2}});
  }
  SECTION("one halfedge of an edge erased without its twin") {
    HalfedgeRecord r = m.halfedge_record(6);
    r.vertex = kErased;
    m.restore_halfedge(6, r);
    expect_named(m, Invariant::TwinErased, kH, 7, {.halfedges = {7}});
  }
}

TEST_CASE("cycles: next-prev, next-cycle, face-degree, face-cycle, face-halfedge, face-simple",
          "[validate][invariant]") {
  SECTION("next without the matching prev") {
    Mesh m = tetrahedron_mesh();
    const Halfedge a = m.face(0).halfedge(), b = a.next(), c = b.next();
    a.set_next(c);  // b is skipped: next(b) = c but prev(c) = a
    expect_named(m, Invariant::NextPrev, kH, b.index(), {.halfedges = {a.index()}});
  }
  SECTION("a face cycle caught in a loop that misses its start") {
    Mesh m = quad_grid();
    const Halfedge h0 = m.face(4).halfedge(), h1 = h0.next(), h2 = h1.next();
    h2.set_next(h1);
    expect_named(m, Invariant::NextCycle, kH, h0.index(), {.faces = {4}});
  }
  SECTION("a face cycle ending in an unset next") {
    Mesh m = quad_grid();
    const Halfedge h0 = m.face(0).halfedge(), h2 = h0.next().next();
    HalfedgeRecord r = m.halfedge_record(h2.index());
    r.next = kNoIndex;
    m.restore_halfedge(h2.index(), r);
    expect_named(m, Invariant::NextCycle, kH, h0.index(), {.halfedges = {h2.index()}});
    expect_named(m, Invariant::IndexRange, kH, h2.index(), {.halfedges = {h2.index()}});
  }
  SECTION("a face of two halfedges") {
    Mesh m = tetrahedron_mesh();
    const Vertex a = m.new_vertex({3, 0, 0}), b = m.new_vertex({4, 0, 0});
    const Halfedge h = m.new_edge(a, b), t = h.twin();
    const Face f = m.new_face();
    h.set_next(t), t.set_next(h), h.set_face(f), t.set_face(f), f.set_halfedge(h);
    a.set_halfedge(h), b.set_halfedge(t);
    expect_named(m, Invariant::FaceDegree, kF, f.index(), {.vertices = {a.index()}}, true);
  }
  SECTION("a halfedge naming another face than its cycle's") {
    Mesh m = tetrahedron_mesh();
    const Halfedge h = m.face(0).halfedge().next();
    h.set_face(m.face(2));
    expect_named(m, Invariant::FaceCycle, kH, h.index(), {.halfedges = {h.index()}}, true);
  }
  SECTION("a halfedge on no face cycle names a face") {
    Mesh m = triangle_grid();
    Halfedge h = find_halfedge(m, 1, 0);  // boundary
    h.set_face(m.face(7));
    expect_named(m, Invariant::FaceCycle, kH, h.index(), {.halfedges = {h.index()}});
  }
  SECTION("a face whose halfedge lies in another face") {
    Mesh m = quad_grid();
    m.face(0).set_halfedge(m.face(1).halfedge());
    expect_named(m, Invariant::FaceHalfedge, kF, 0, {.faces = {0}}, true);
  }
  SECTION("a face visiting a vertex twice") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    soup.add_face({0, 1, 2, 0, 3, 4});
    Mesh m = raw_mesh(soup);
    expect_named(m, Invariant::FaceSimple, kF, 0, {.faces = {0}});
  }
}

TEST_CASE("origins and fans: halfedge-origin, vertex-halfedge, vertex-fan",
          "[validate][invariant]") {
  SECTION("a halfedge moved to another origin") {
    Mesh m = triangle_grid();
    const Halfedge h = find_halfedge(m, 6, 7), p = h.prev();
    h.set_vertex(m.vertex(12));
    expect_named(m, Invariant::HalfedgeOrigin, kH, p.index(), {.halfedges = {h.index()}});
  }
  SECTION("an edge from a vertex to itself") {
    Mesh m = tetrahedron_mesh();
    const Halfedge h = m.halfedge(0);
    h.set_vertex(h.tip());
    expect_named(m, Invariant::HalfedgeOrigin, kH, 0, {.edges = {0}});
  }
  SECTION("a vertex whose halfedge starts elsewhere") {
    Mesh m = quad_grid();
    m.vertex(5).set_halfedge(find_halfedge(m, 6, 10));
    expect_named(m, Invariant::VertexHalfedge, kV, 5, {.vertices = {5}}, true);
  }
  SECTION("two closed fans meeting at one vertex (hourglass)") {
    PolygonSoup soup = tetrahedron_soup();
    for (glm::dvec3 p : {glm::dvec3(-1, 0, 0), {0, -1, 0}, {0, 0, -1}}) soup.positions.push_back(p);
    for (auto f : {std::vector<Index>{0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 6, 5}}) soup.add_face(f);
    Mesh m = raw_mesh(soup);
    // A local check sees a second fan only if its region reaches into both sheets.
    expect_named(m, Invariant::VertexFan, kV, 0, {.vertices = {0, 1, 4}}, true);
  }
}

TEST_CASE("boundary: boundary-gap, boundary-halfedge, boundary-loop", "[validate][invariant]") {
  SECTION("two boundary gaps in one fan (bowtie on one loop)") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    soup.add_face({0, 1, 2}), soup.add_face({0, 3, 4});
    Mesh m = raw_mesh(soup);
    find_halfedge(m, 1, 0).set_next(find_halfedge(m, 0, 4));
    find_halfedge(m, 3, 0).set_next(find_halfedge(m, 0, 2));
    m.vertex(0).set_halfedge(find_halfedge(m, 0, 2));
    expect_named(m, Invariant::BoundaryGap, kV, 0, {.vertices = {0}}, true);
  }
  SECTION("the same bowtie on two loops is an hourglass") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    soup.add_face({0, 1, 2}), soup.add_face({0, 3, 4});
    Mesh m = raw_mesh(soup);
    find_halfedge(m, 1, 0).set_next(find_halfedge(m, 0, 2));
    find_halfedge(m, 3, 0).set_next(find_halfedge(m, 0, 4));
    expect_named(m, Invariant::VertexFan, kV, 0, {.vertices = {0, 1, 3}}, true);
  }
  SECTION("a boundary vertex storing an interior halfedge") {
    Mesh m = triangle_grid();
    m.vertex(2).set_halfedge(find_halfedge(m, 2, 7));
    expect_named(m, Invariant::BoundaryHalfedge, kV, 2, {.vertices = {2}}, true);
  }
  SECTION("a boundary halfedge whose next lies in a face") {
    Mesh m = triangle_grid();
    const Halfedge h = find_halfedge(m, 2, 1);
    h.set_next(find_halfedge(m, 1, 6));
    expect_named(m, Invariant::BoundaryLoop, kH, h.index(), {.halfedges = {h.index()}});
  }
  SECTION("an edge without faces") {
    Mesh m = quad_grid();
    const Vertex a = m.new_vertex({5, 5, 0}), b = m.new_vertex({6, 5, 0});
    const Halfedge h = m.new_edge(a, b);
    h.set_next(h.twin()), h.twin().set_next(h), a.set_halfedge(h), b.set_halfedge(h.twin());
    expect_named(m, Invariant::BoundaryLoop, kH, h.index(), {.vertices = {b.index()}}, true);
  }
}

TEST_CASE("vertices and edges: isolated-vertex, duplicate-edge, finite-position",
          "[validate][invariant]") {
  SECTION("an isolated vertex, unless allowed") {
    Mesh m = quad_grid();
    const Vertex v = m.new_vertex({0, 0, 1});
    expect_named(m, Invariant::IsolatedVertex, kV, v.index(), {.vertices = {v.index()}}, true);
    CHECK(validate(m, {.allow_isolated_vertices = true}).total == 0);
    CHECK(validate_local(m, {.vertices = {v.index()}}, {.allow_isolated_vertices = true}).ok());
  }
  SECTION("two edges joining the same vertices (a ring of two quads)") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 1}};
    soup.add_face({0, 1, 3, 2}), soup.add_face({1, 0, 2, 3});
    Mesh m = raw_mesh(soup, {{0, 1}, {2, 3}});
    const std::vector<Index> bottoms = all_edges_between(m, 0, 1);
    REQUIRE(bottoms.size() == 2);
    const Index bottom = std::max(bottoms[0], bottoms[1]);
    expect_named(m, Invariant::DuplicateEdge, kE, bottom, {.vertices = {0}}, true);
    CHECK(validate(m).total == 2);  // bottom and top, each once
  }
  SECTION("a position that is not finite") {
    Mesh m = tetrahedron_mesh();
    m.vertex(1).set_position({0, std::numeric_limits<double>::quiet_NaN(), 0});
    m.vertex(2).set_position({std::numeric_limits<double>::infinity(), 0, 0});
    expect_named(m, Invariant::FinitePosition, kV, 1, {.vertices = {1}}, true);
    expect_named(m, Invariant::FinitePosition, kV, 2, {.faces = {0}}, true);
  }
}
