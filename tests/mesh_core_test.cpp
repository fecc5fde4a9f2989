// Protects the Mesh core: allocation, navigation, circulators, erasure + garbage
// collection, attributes, deep copy and (in checked builds) handle checks.
#include <catch2/catch.hpp>

#include "mesh/mesh.h"

using namespace dgp;

namespace {
// One triangle a,b,c linked by hand through the setter API: 3 edges, 1 face, 1 boundary loop.
Mesh lone_triangle() {
  Mesh m;
  Vertex a = m.new_vertex({0, 0, 0}), b = m.new_vertex({1, 0, 0}), c = m.new_vertex({0, 1, 0});
  Halfedge ab = m.new_edge(a, b), bc = m.new_edge(b, c), ca = m.new_edge(c, a);
  Face f = m.new_face();
  ab.set_next(bc), bc.set_next(ca), ca.set_next(ab);
  ab.twin().set_next(ca.twin()), ca.twin().set_next(bc.twin()), bc.twin().set_next(ab.twin());
  for (Halfedge h : {ab, bc, ca}) h.set_face(f);
  f.set_halfedge(ab);
  a.set_halfedge(ca.twin()), b.set_halfedge(ab.twin()), c.set_halfedge(bc.twin());
  return m;
}
}  // namespace

TEST_CASE("navigation follows the records", "[mesh][core]") {
  Mesh m = lone_triangle();
  REQUIRE(m.n_vertices() == 3);
  REQUIRE(m.n_edges() == 3);
  REQUIRE(m.n_halfedges() == 6);
  REQUIRE(m.n_faces() == 1);

  Face f = m.face(0);
  CHECK(f.degree() == 3);
  CHECK(f.is_triangle());
  Halfedge h = f.halfedge();
  CHECK(h.next().next().next() == h);
  CHECK(h.prev() == h.next().next());
  CHECK(h.twin().twin() == h);
  CHECK(h.twin().is_boundary());
  CHECK(h.tip() == h.next().vertex());
  CHECK(h.edge().halfedge() == Halfedge(&m, 0));

  SECTION("vertices on the boundary store their boundary halfedge") {
    for (Vertex v : m.vertices()) {
      CHECK(v.is_boundary());
      CHECK(v.halfedge().is_boundary());
      CHECK(v.degree() == 2);
      int faces = 0;
      for (Face g : v.faces()) faces += (g == f);
      CHECK(faces == 1);
    }
  }
  SECTION("boundary loops") {
    auto loops = m.boundary_loops();
    REQUIRE(loops.size() == 1);
    int n = 0;
    for (Halfedge g : LoopRange(loops[0])) n += g.is_boundary();
    CHECK(n == 3);
  }
  SECTION("face circulators visit corners in next order") {
    std::vector<Index> ids;
    for (Vertex v : f.vertices()) ids.push_back(v.index());
    CHECK(ids == std::vector<Index>{0, 1, 2});
    int adjacent = 0;
    for (Face g : f.faces()) adjacent += !g.is_null();
    CHECK(adjacent == 0);
  }
}

TEST_CASE("erasure is deferred until garbage collection", "[mesh][core]") {
  Mesh m = lone_triangle();
  VertexData<int> tag(m, -1);
  for (Vertex v : m.vertices()) tag[v] = int(v.index()) * 10;
  Vertex extra = m.new_vertex({5, 5, 5});
  CHECK(tag[extra] == -1);  // attributes grow with the mesh
  tag[extra] = 99;
  m.erase(m.vertex(1));
  CHECK(m.n_vertices() == 3);
  CHECK(m.vertex_slots() == 4);
  CHECK(m.has_garbage());
  CHECK(to_string(m.vertex(1)) == "v1(erased)");
  std::vector<Index> live;
  for (Vertex v : m.vertices()) live.push_back(v.index());
  CHECK(live == std::vector<Index>{0, 2, 3});

  Remap remap = m.garbage_collection();
  CHECK(remap.vertex == std::vector<Index>{0, kNoIndex, 1, 2});
  CHECK(m.vertex_slots() == 3);
  CHECK(!m.has_garbage());
  CHECK(tag[Index(1)] == 20);
  CHECK(tag[Index(2)] == 99);
  // The halfedge that pointed at v2 now points at its new index 1.
  CHECK(m.halfedge(4).vertex().index() == 1);
}

TEST_CASE("a deep copy is independent", "[mesh][core]") {
  Mesh m = lone_triangle();
  Mesh copy = m;
  copy.vertex(0).set_position({7, 7, 7});
  CHECK(m.vertex(0).position() == glm::dvec3(0, 0, 0));
  CHECK(copy.vertex(0).mesh() == &copy);
  CHECK(copy.halfedge_record(0) == m.halfedge_record(0));
}

#ifdef DGP_CHECKED
TEST_CASE("checked builds reject bad handles naming the call", "[mesh][checked]") {
  Mesh m = lone_triangle();
  Mesh other = lone_triangle();
  CHECK_THROWS_WITH(Halfedge(&m, 40).next(),
                    Catch::Contains("Halfedge::next: h40 is out of range"));
  CHECK_THROWS_WITH(Halfedge().twin(), Catch::Contains("Halfedge::twin: called on a null"));
  CHECK_THROWS_WITH(m.halfedge(0).set_next(other.halfedge(1)),
                    Catch::Contains("belongs to another mesh"));
  m.erase(m.face(0));
  CHECK_THROWS_WITH(m.face(0).halfedge(), Catch::Contains("f0(erased) was erased"));
}
#endif
