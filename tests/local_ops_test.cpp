// Protects assignment A1, the local operations (contracts in src/assignment/local_ops.h),
// with hand-made cases per operation, on the track this test is built for (see
// local_ops_fixtures.h). On the student track every operation throws NotImplemented,
// which Catch reports as a failed test case, never a crash.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <span>
#include <vector>

#include <catch2/catch.hpp>

#include "local_ops_fixtures.h"
#include "mesh/builder.h"
#include "mesh/primitives.h"

using namespace dgp;
using namespace dgp::test;

namespace {

// --- meshes ---

Mesh soup_mesh(std::vector<glm::dvec3> positions, std::initializer_list<std::vector<Index>> faces) {
  PolygonSoup soup;
  soup.positions = std::move(positions);
  for (const auto& face : faces) soup.add_face(std::span(face.data(), face.size()));
  return mesh_from_soup(soup);
}

Mesh lone_triangle() { return soup_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}); }

// The same triangle linked by hand so that every edge's even halfedge is the boundary one
// (the builder always puts a face on the even side).
Mesh lone_triangle_boundary_first() {
  Mesh m;
  const Vertex a = m.new_vertex({0, 0, 0}), b = m.new_vertex({1, 0, 0}),
               c = m.new_vertex({0, 1, 0});
  const Halfedge ab = m.new_edge(b, a).twin(), bc = m.new_edge(c, b).twin(),
                 ca = m.new_edge(a, c).twin();
  const Face f = m.new_face();
  ab.set_next(bc), bc.set_next(ca), ca.set_next(ab);
  ab.twin().set_next(ca.twin()), ca.twin().set_next(bc.twin()), bc.twin().set_next(ab.twin());
  for (Halfedge h : {ab, bc, ca}) h.set_face(f);
  f.set_halfedge(ab);
  a.set_halfedge(ca.twin()), b.set_halfedge(ab.twin()), c.set_halfedge(bc.twin());
  return m;
}

// Unit square split along the diagonal 0-2.
Mesh square() {
  return soup_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
}

// Centre 0 (interior, degree 6) and a boundary ring 1..6.
Mesh hex_fan() {
  std::vector<glm::dvec3> p{{0, 0, 0}};
  for (int i = 0; i < 6; ++i)
    p.push_back({std::cos(i * 1.0471975511965976), std::sin(i * 1.0471975511965976), 0});
  return soup_mesh(p, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 6}, {0, 6, 1}});
}

// Triangle 1,2,3 around the interior vertex 0 of degree 3.
Mesh degree3_fan() {
  return soup_mesh({{0.3, 0.3, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                   {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}});
}

Mesh octahedron() {
  return soup_mesh(
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

// Two triangles glued along all three edges.
Mesh pillow() { return soup_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}); }

// Two unit quads side by side sharing the edge 1-4.
Mesh quad_pair() {
  return soup_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}},
                   {{0, 1, 4, 3}, {1, 2, 5, 4}});
}

// A triangle and a quad sharing the edge 1-3.
Mesh triangle_and_quad() {
  return soup_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}, {2, 1, 0}},
                   {{0, 1, 3}, {1, 2, 4, 3}});
}

// Triangular prism: triangles 0,1,2 (bottom) and 3,4,5 (top), three side quads.
Mesh prism() {
  return soup_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}},
                   {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}});
}

Edge edge_of(Mesh& m, Index a, Index b) {
  for (Halfedge h : m.vertex(a).outgoing())
    if (h.tip().index() == b) return h.edge();
  FAIL("no edge " << a << "-" << b);
  return {};
}

std::vector<Index> neighbor_ids(Vertex v) {
  std::vector<Index> ids;
  for (Vertex w : v.neighbors()) ids.push_back(w.index());
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<Index> sorted(std::vector<Index> ids) {
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool all_triangles(const Mesh& m) {
  for (Face f : m.faces())
    if (!f.is_triangle()) return false;
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// §2 flip_edge

TEST_CASE("flip_edge: interior edge of a closed triangle mesh", "[A1][flip]") {
  Mesh m = octahedron();
  const Edge e = edge_of(m, 0, 2);
  const Halfedge h = e.halfedge();
  const Vertex a = h.vertex(), b = h.tip(), c = h.next().tip(), d = h.twin().next().tip();
  const Counts before = counts(m);
  const std::vector<glm::dvec3> positions = m.positions();

  const auto result = ops().flip_edge(m, e);
  REQUIRE(result == e);
  require_valid(m);
  CHECK(counts(m) == before);
  CHECK(m.positions() == positions);
  CHECK(h.vertex() == d);
  CHECK(h.tip() == c);
  CHECK(a.degree() == 3);
  CHECK(b.degree() == 3);
  CHECK(c.degree() == 5);
  CHECK(d.degree() == 5);
  CHECK(all_triangles(m));
}

TEST_CASE("flip_edge: the diagonal of a square, twice", "[A1][flip]") {
  Mesh m = square();
  const Edge e = edge_of(m, 0, 2);
  REQUIRE(ops().flip_edge(m, e) == e);
  require_valid(m);
  CHECK(sorted({e.v0().index(), e.v1().index()}) == std::vector<Index>{1, 3});
  CHECK(m.vertex(0).degree() == 2);  // boundary corners may drop to degree 2
  CHECK(m.vertex(1).degree() == 3);
  REQUIRE(ops().flip_edge(m, e) == e);
  require_valid(m);
  CHECK(sorted({e.v0().index(), e.v1().index()}) == std::vector<Index>{0, 2});
}

TEST_CASE("flip_edge: polygons keep their degrees", "[A1][flip][polygon]") {
  Mesh m = quad_pair();
  const Edge e = edge_of(m, 1, 4);
  const Halfedge h = e.halfedge();
  const Vertex c = h.next().tip(), d = h.twin().next().tip();
  REQUIRE(ops().flip_edge(m, e) == e);
  require_valid(m);
  CHECK(h.vertex() == d);
  CHECK(h.tip() == c);
  for (Face f : m.faces()) CHECK(f.degree() == 4);
}

TEST_CASE("flip_edge: refusals leave the mesh unchanged", "[A1][flip][refusal]") {
  auto refuse = [](Mesh m, Index a, Index b) {
    const Edge e = edge_of(m, a, b);
    require_refused(m, [&] { return ops().flip_edge(m, e); });
  };
  SECTION("(1) boundary edges") {
    refuse(square(), 0, 1);
    refuse(lone_triangle(), 0, 1);
    refuse(lone_triangle_boundary_first(), 1, 2);
  }
  SECTION("(2) the new endpoints coincide") { refuse(pillow(), 0, 1); }
  SECTION("(3) the new edge exists: tetrahedron, degree-3 vertex") {
    Mesh t = tetrahedron();
    for (Edge e : t.edges()) require_refused(t, [&] { return ops().flip_edge(t, e); });
    refuse(degree3_fan(), 0, 1);
  }
  SECTION("(4) a face would visit a vertex twice") {
    Mesh m = quad_pair();
    const auto mid = ops().split_edge(m, edge_of(m, 1, 4));  // a vertex of degree 2
    REQUIRE(mid);
    const Edge e = edge_of(m, 1, mid->index());
    require_refused(m, [&] { return ops().flip_edge(m, e); });
  }
}

// ---------------------------------------------------------------------------------------
// §3 split_edge

TEST_CASE("split_edge: interior edge between two triangles", "[A1][split]") {
  Mesh m = octahedron();
  const Edge e = edge_of(m, 0, 2);
  const Halfedge h = e.halfedge();
  const Vertex a = h.vertex(), b = h.tip(), c = h.next().tip(), d = h.twin().next().tip();
  const glm::dvec3 mid = 0.5 * (a.position() + b.position());
  const Counts before = counts(m);

  const auto v = ops().split_edge(m, e);
  REQUIRE(v);
  require_valid(m);
  CHECK(counts(m) == before + Counts{1, 3, 2});
  CHECK(near(v->position(), mid));
  CHECK(neighbor_ids(*v) == sorted({a.index(), b.index(), c.index(), d.index()}));
  CHECK((v->halfedge().tip() == a || v->halfedge().tip() == b));
  CHECK_FALSE(v->is_boundary());
  CHECK(all_triangles(m));
  CHECK(a.degree() == 4);
  CHECK(c.degree() == 5);
}

TEST_CASE("split_edge: boundary edges", "[A1][split][boundary]") {
  auto check_boundary_split = [](Mesh& m, Edge e, Counts delta) {
    const Vertex a = e.v0(), b = e.v1();
    const Counts before = counts(m);
    const auto v = ops().split_edge(m, e);
    REQUIRE(v);
    require_valid(m);
    CHECK(counts(m) == before + delta);
    CHECK(v->is_boundary());
    CHECK(v->halfedge().is_boundary());
    CHECK((v->halfedge().tip() == a || v->halfedge().tip() == b));
    CHECK(near(v->position(), 0.5 * (a.position() + b.position())));
  };
  SECTION("a square's side") {
    Mesh m = square();
    check_boundary_split(m, edge_of(m, 0, 1), {1, 2, 1});
  }
  SECTION("every edge of a lone triangle, face on either halfedge") {
    for (int i = 0; i < 3; ++i) {
      Mesh m = lone_triangle(), r = lone_triangle_boundary_first();
      check_boundary_split(m, m.edge(Index(i)), {1, 2, 1});
      check_boundary_split(r, r.edge(Index(i)), {1, 2, 1});
    }
  }
  SECTION("a quad's side") {
    Mesh m = quad_pair();
    check_boundary_split(m, edge_of(m, 0, 1), {1, 1, 0});
  }
}

TEST_CASE("split_edge: polygons gain a corner", "[A1][split][polygon]") {
  SECTION("two quads") {
    Mesh m = quad_pair();
    const auto v = ops().split_edge(m, edge_of(m, 1, 4));
    REQUIRE(v);
    require_valid(m);
    CHECK(counts(m) == Counts{7, 8, 2});
    CHECK(v->degree() == 2);
    for (Face f : m.faces()) CHECK(f.degree() == 5);
  }
  SECTION("a triangle and a quad") {
    Mesh m = triangle_and_quad();
    const auto v = ops().split_edge(m, edge_of(m, 1, 3));
    REQUIRE(v);
    require_valid(m);
    CHECK(counts(m) == Counts{6, 8, 3});
    CHECK(v->degree() == 3);
  }
  SECTION("a tetrahedron") {
    Mesh m = tetrahedron();
    REQUIRE(ops().split_edge(m, m.edge(0)));
    require_valid(m);
    CHECK(counts(m) == Counts{5, 9, 6});
  }
}

// ---------------------------------------------------------------------------------------
// §4 collapse_edge

TEST_CASE("collapse_edge: interior edge of a closed triangle mesh", "[A1][collapse]") {
  Mesh m = octahedron();
  const Edge e = edge_of(m, 0, 2);
  const Vertex a = e.v0(), b = e.v1();
  const glm::dvec3 mid = 0.5 * (a.position() + b.position());
  std::vector<Index> expected;
  for (Vertex w : {a, b})
    for (Index i : neighbor_ids(w))
      if (i != a.index() && i != b.index()) expected.push_back(i);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());

  const auto v = ops().collapse_edge(m, e);
  REQUIRE(v);
  require_valid(m);
  CHECK(counts(m) == Counts{5, 9, 6});
  CHECK(near(v->position(), mid));
  CHECK(neighbor_ids(*v) == expected);
  m.garbage_collection();
  require_valid(m);
}

TEST_CASE("collapse_edge: edges touching the boundary", "[A1][collapse][boundary]") {
  auto check_collapse = [](Mesh& m, Edge e, Counts delta) {
    const glm::dvec3 mid = 0.5 * (e.v0().position() + e.v1().position());
    const Counts before = counts(m);
    const auto v = ops().collapse_edge(m, e);
    REQUIRE(v);
    require_valid(m);
    CHECK(counts(m) == before + delta);
    CHECK(near(v->position(), mid));
    CHECK(v->is_boundary());
    CHECK(v->halfedge().is_boundary());
  };
  SECTION("a spoke from an interior vertex to the boundary") {
    Mesh m = hex_fan();
    check_collapse(m, edge_of(m, 0, 1), {-1, -3, -2});
  }
  SECTION("a boundary edge") {
    Mesh m = hex_fan();
    check_collapse(m, edge_of(m, 1, 2), {-1, -2, -1});
  }
  SECTION("a square's side leaves one triangle") {
    Mesh m = square();
    check_collapse(m, edge_of(m, 0, 1), {-1, -2, -1});
  }
  SECTION("the spoke of a degree-3 vertex leaves one triangle") {
    Mesh m = degree3_fan();
    check_collapse(m, edge_of(m, 0, 1), {-1, -3, -2});
  }
  SECTION("a boundary edge whose even halfedge is the boundary one") {
    Mesh m = lone_triangle_boundary_first();
    REQUIRE(ops().split_edge(m, m.edge(0)));  // two triangles, still boundary-first
    REQUIRE(m.edge(1).halfedge().is_boundary());
    check_collapse(m, m.edge(1), {-1, -2, -1});
  }
}

TEST_CASE("collapse_edge: polygons lose a corner", "[A1][collapse][polygon]") {
  Mesh m = grid(2, 2, false);  // 3x3 vertices, centre 4
  const Edge e = edge_of(m, 4, 1);
  const auto v = ops().collapse_edge(m, e);
  REQUIRE(v);
  require_valid(m);
  CHECK(counts(m) == Counts{8, 11, 4});
  int triangles = 0;
  for (Face f : m.faces()) triangles += f.is_triangle();
  CHECK(triangles == 2);
}

TEST_CASE("collapse_edge: refusals leave the mesh unchanged", "[A1][collapse][refusal]") {
  auto refuse = [](Mesh m, Index a, Index b) {
    const Edge e = edge_of(m, a, b);
    require_refused(m, [&] { return ops().collapse_edge(m, e); });
  };
  SECTION("(1) a lone triangle") {
    for (Index i = 0; i < 3; ++i) refuse(lone_triangle(), i, (i + 1) % 3);
  }
  SECTION("(2) two triangles with the same third corner") { refuse(pillow(), 0, 1); }
  SECTION("(3) link condition: a shared neighbour off the edge's triangles") {
    refuse(degree3_fan(), 1, 2);
  }
  SECTION("(4) two boundary vertices joined through the interior") { refuse(square(), 0, 2); }
  SECTION("(5) a tetrahedron") {
    Mesh t = tetrahedron();
    for (Edge e : t.edges()) require_refused(t, [&] { return ops().collapse_edge(t, e); });
  }
  SECTION("(6) a triangle in the notch of one polygon") {
    refuse(soup_mesh({{0, 0, 0}, {1, 0, 0}, {0.5, 0.3, 0}, {1, 1, 0}, {0, 1, 0}},
                     {{0, 1, 2}, {0, 2, 1, 3, 4}}),
           0, 1);
  }
  SECTION("(7) a face off the edge holds both endpoints") {
    refuse(soup_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}},
                     {{0, 1, 2, 3, 4, 5}, {0, 3, 2, 1}, {3, 0, 5, 4}}),
           0, 3);
  }
}

// ---------------------------------------------------------------------------------------
// §5 triangulate_face

TEST_CASE("triangulate_face: fans from the face's halfedge", "[A1][triangulate]") {
  SECTION("a triangle is returned unchanged") {
    Mesh m = lone_triangle();
    const Snapshot before(m);
    CHECK(ops().triangulate_face(m, m.face(0)) == m.face(0));
    CHECK(Snapshot(m) == before);
  }
  SECTION("a hexagon becomes four triangles around its first corner") {
    Mesh m = soup_mesh({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 2, 0}, {-1, 1, 0}},
                       {{0, 1, 2, 3, 4, 5}});
    const Face f = m.face(0);
    const Halfedge h0 = f.halfedge();
    const Vertex v = h0.vertex();
    REQUIRE(ops().triangulate_face(m, f) == f);
    require_valid(m);
    CHECK(counts(m) == Counts{6, 9, 4});
    CHECK(all_triangles(m));
    CHECK(h0.face() == f);
    for (Face g : m.faces()) {
      bool holds_v = false;
      for (Vertex w : g.vertices()) holds_v |= (w == v);
      CHECK(holds_v);
    }
  }
  SECTION("every face of a cube") {
    Mesh m = cube();
    for (Index i = 0; i < 6; ++i) REQUIRE(ops().triangulate_face(m, m.face(i)));
    require_valid(m);
    CHECK(counts(m) == Counts{8, 18, 12});
    CHECK(all_triangles(m));
  }
  SECTION("refused when the fan would duplicate an edge") {
    // Quad 0,1,2,3 whose diagonal 0-2 already exists on the other side.
    Mesh m = soup_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                       {{0, 1, 2, 3}, {0, 2, 1}, {0, 3, 2}});
    const Face q = m.face(0);
    q.set_halfedge(edge_of(m, 0, 1).halfedge());  // fan from 0: refused
    require_refused(m, [&] { return ops().triangulate_face(m, q); });
    q.set_halfedge(edge_of(m, 0, 1).halfedge().next());  // fan from 1: fine
    REQUIRE(ops().triangulate_face(m, q) == q);
    require_valid(m);
    CHECK(counts(m) == Counts{4, 6, 4});
  }
}

// ---------------------------------------------------------------------------------------
// §6 extra credit

TEST_CASE("collapse_face: to the centroid", "[A1][extra][collapse_face]") {
  auto check_collapse = [](Mesh& m, Face f, Counts after) {
    glm::dvec3 centroid(0.0);
    for (Vertex v : f.vertices()) centroid += v.position();
    centroid /= double(f.degree());
    const auto v = ops().collapse_face(m, f);
    REQUIRE(v);
    require_valid(m);
    CHECK(counts(m) == after);
    CHECK(near(v->position(), centroid));
  };
  SECTION("a cube face leaves a pyramid") {
    Mesh m = cube();
    check_collapse(m, m.face(0), {5, 8, 5});
  }
  SECTION("an octahedron face leaves a tetrahedron") {
    Mesh m = octahedron();
    check_collapse(m, m.face(0), {4, 6, 4});
  }
  SECTION("a prism's triangle leaves a tetrahedron") {
    Mesh m = prism();
    check_collapse(m, m.face(1), {4, 6, 4});
  }
  SECTION("refusals") {
    for (Mesh m : {grid(2, 2, false), tetrahedron(), prism(), pillow()}) {
      const Face f = m.n_faces() == 5 ? m.face(2) : m.face(0);  // the prism: a side quad
      require_refused(m, [&] { return ops().collapse_face(m, f); });
    }
  }
}

TEST_CASE("dissolve_edge: merges two faces", "[A1][extra][dissolve]") {
  SECTION("a square's diagonal") {
    Mesh m = square();
    const auto f = ops().dissolve_edge(m, edge_of(m, 0, 2));
    REQUIRE(f);
    require_valid(m);
    CHECK(counts(m) == Counts{4, 4, 1});
    CHECK(f->degree() == 4);
  }
  SECTION("a tetrahedron edge, then one whose faces share another vertex") {
    Mesh m = tetrahedron();
    REQUIRE(ops().dissolve_edge(m, m.edge(0)));
    require_valid(m);
    CHECK(counts(m) == Counts{4, 5, 3});
    int refused = 0;
    for (Edge e : m.edges()) {  // a quad edge: the quad and the triangle share 3 corners
      if (e.halfedge().face().degree() + e.halfedge().twin().face().degree() != 7) continue;
      require_refused(m, [&] { return ops().dissolve_edge(m, e); });
      ++refused;
    }
    CHECK(refused == 4);
  }
  SECTION("refusals: boundary, an endpoint of degree 2") {
    Mesh m = square();
    require_refused(m, [&] { return ops().dissolve_edge(m, edge_of(m, 0, 1)); });
    Mesh q = quad_pair();
    const auto mid = ops().split_edge(q, edge_of(q, 1, 4));
    REQUIRE(mid);
    require_refused(q, [&] { return ops().dissolve_edge(q, edge_of(q, 1, mid->index())); });
  }
}

TEST_CASE("extrude_face: a new ring joined by quads", "[A1][extra][extrude]") {
  for (Mesh m : {cube(), octahedron(), grid(2, 2, false)}) {
    const Face f = m.face(0);
    std::vector<glm::dvec3> corners;
    for (Vertex v : f.vertices()) corners.push_back(v.position());
    const long n = long(corners.size());
    const Counts before = counts(m);
    const Index first_new = Index(m.vertex_slots());
    REQUIRE(ops().extrude_face(m, f) == f);
    require_valid(m);
    CHECK(counts(m) == before + Counts{n, 2 * n, n});
    std::size_t i = 0;
    for (Vertex v : f.vertices()) {
      CHECK(v.index() >= first_new);
      CHECK(v.position() == corners[i++]);
    }
    for (Vertex v : f.vertices())
      for (Face g : v.faces())
        if (g != f) CHECK(g.degree() == 4);
  }
}
