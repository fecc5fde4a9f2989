// Protects read-only meshes: while a FreezeGuard holds a mesh, a checked build (DGP_CHECKED)
// refuses every write to it, through a handle of a const Mesh& included, naming the call
// and leaving the mesh as it was; the grader's runner freezes the mesh around the
// student's queries. An unchecked build does not look (the check compiles away).
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "journal/journal.h"
#include "mesh/primitives.h"
#include "mesh/validate.h"
#ifdef DGP_TEST_GRADER_RUNNER
#include "grader/parts/a6_queries.h"
#endif

using namespace dgp;

namespace {

// What a student's query might do to the mesh it was given as const.
void write_through_const(const Mesh& m) { m.vertex(0).set_position({9, 9, 9}); }

}  // namespace

#ifdef DGP_CHECKED

namespace {
// The raw arrays, to show that a refused write changed nothing.
struct Raw {
  std::vector<HalfedgeRecord> halfedges;
  std::vector<Index> vertices, faces;
  std::vector<glm::dvec3> positions;
  bool operator==(const Raw&) const = default;
};
Raw raw(const Mesh& m) {
  Raw r;
  for (Index h = 0; h < m.halfedge_slots(); ++h) r.halfedges.push_back(m.halfedge_record(h));
  for (Index v = 0; v < m.vertex_slots(); ++v) r.vertices.push_back(m.vertex_halfedge(v));
  for (Index f = 0; f < m.face_slots(); ++f) r.faces.push_back(m.face_halfedge(f));
  r.positions = m.positions();
  return r;
}
}  // namespace

TEST_CASE("a setter reached through a const Mesh& of a frozen mesh throws", "[freeze]") {
  Mesh mesh = icosphere(1);
  const Raw before = raw(mesh);
  const Mesh& held = mesh;
  {
    const FreezeGuard frozen(held);
    CHECK(held.is_frozen());
    CHECK_THROWS_MATCHES(write_through_const(held), FrozenMesh,
                         Catch::Matchers::Message("Vertex::set_position on a frozen mesh (it is "
                                                  "read-only here: only queries may run on it)"));
  }
  CHECK(raw(mesh) == before);
  CHECK_FALSE(held.is_frozen());
  write_through_const(held);  // the guard has ended: writable again
  CHECK(mesh.vertex(0).position() == glm::dvec3(9, 9, 9));
}

TEST_CASE("every write to a frozen mesh throws naming its call, and changes nothing", "[freeze]") {
  Mesh mesh = icosphere(1);
  const Raw before = raw(mesh);
  const Halfedge h = mesh.halfedge(6);
  const Vertex v = mesh.vertex(3);
  const Face f = mesh.face(2);
  const FreezeGuard frozen(mesh);
  auto refused = [&](auto write, const std::string& call) {
    INFO(call);
    CHECK_THROWS_MATCHES(write(), FrozenMesh,
                         Catch::Matchers::Predicate<FrozenMesh>([&](const FrozenMesh& e) {
                           return std::string(e.what()).rfind(call + " on a frozen mesh", 0) == 0;
                         }));
  };
  refused([&] { h.set_next(h.next()); }, "Halfedge::set_next");
  refused([&] { h.set_vertex(h.vertex()); }, "Halfedge::set_vertex");
  refused([&] { h.set_face(h.face()); }, "Halfedge::set_face");
  refused([&] { v.set_halfedge(v.halfedge()); }, "Vertex::set_halfedge");
  refused([&] { v.set_position({0, 0, 0}); }, "Vertex::set_position");
  refused([&] { f.set_halfedge(f.halfedge()); }, "Face::set_halfedge");
  refused([&] { mesh.new_vertex({0, 0, 0}); }, "Mesh::new_vertex");
  refused([&] { mesh.new_edge(v, h.vertex()); }, "Mesh::new_edge");
  refused([&] { mesh.new_face(); }, "Mesh::new_face");
  refused([&] { mesh.erase(f); }, "Mesh::erase");
  refused([&] { mesh.erase(h.edge()); }, "Mesh::erase");
  refused([&] { mesh.erase(v); }, "Mesh::erase");
  refused([&] { mesh.garbage_collection(); }, "Mesh::garbage_collection");
  refused([&] { mesh.reserve(100, 100, 100); }, "Mesh::reserve");
  const Mesh other = icosphere(0);
  refused([&] { mesh = other; }, "Mesh::operator=");
  refused([&] { mesh = icosphere(0); }, "Mesh::operator=");  // a move assignment
  Mesh outside = icosphere(0);
  refused([&] { std::swap(mesh, outside); }, "Mesh::operator=");
  CHECK(validate(outside).ok());
  CHECK(raw(mesh) == before);
  CHECK(validate(mesh).ok());
}

TEST_CASE("freezing nests, and belongs to the object, not to its copies", "[freeze]") {
  Mesh mesh = icosphere(0);
  {
    const FreezeGuard outer(mesh);
    { const FreezeGuard inner(mesh); }
    CHECK(mesh.is_frozen());  // the outer guard still holds it
    Mesh copy = mesh;
    CHECK_FALSE(copy.is_frozen());
    CHECK_NOTHROW(copy.vertex(0).set_position({1, 2, 3}));
    Mesh moved = std::move(copy);
    CHECK_FALSE(moved.is_frozen());
    // Moving from a frozen mesh copies it: it must not change.
    const std::size_t vertices = mesh.n_vertices();
    Mesh taken = std::move(mesh);
    CHECK(mesh.n_vertices() == vertices);
    CHECK(taken.n_vertices() == vertices);
    CHECK_FALSE(taken.is_frozen());
    moved = std::move(mesh);
    CHECK(mesh.n_vertices() == vertices);
  }
  CHECK_FALSE(mesh.is_frozen());
}

TEST_CASE("a journal cannot undo on a frozen mesh", "[freeze][journal]") {
  Mesh mesh = icosphere(0);
  Journal journal(mesh);
  mesh.vertex(1).set_position({0, 0, 2});
  journal.commit("move", StepKind::Explicit);
  const Raw before = raw(mesh);
  const FreezeGuard frozen(mesh);
  CHECK_THROWS_AS(journal.undo(), FrozenMesh);
  CHECK(raw(mesh) == before);
}

#ifdef DGP_TEST_GRADER_RUNNER
TEST_CASE("the runner freezes the mesh around the student's queries", "[freeze][grader]") {
  Track writing{};
  writing.name = "writing";
  writing.closest_point_on_mesh = [](const Mesh& m, const glm::dvec3& p) {
    write_through_const(m);  // "just normalising the input"
    return ClosestPoint{p, 0, 0};
  };
  Mesh mesh = icosphere(1);
  const Raw before = raw(mesh);
  grader::QueriesTask task;
  task.queries.push_back({.kind = grader::QueryKind::Mesh, .p = {0, 0, 2}});
  const grader::QueriesResult result = grader::run_queries(task, writing, mesh);
  REQUIRE(result.answers.size() == 1);
  CHECK(result.answers[0].status == grader::OutcomeStatus::Threw);
  CHECK_FALSE(result.answers[0].invalid_input);  // not mistaken for a refusal of bad input
  CHECK_THAT(result.answers[0].message, Catch::StartsWith("Vertex::set_position on a frozen mesh"));
  CHECK(raw(mesh) == before);
  CHECK_FALSE(mesh.is_frozen());
}
#endif

#else

TEST_CASE("an unchecked build does not look at the freeze", "[freeze]") {
  Mesh mesh = icosphere(0);
  const FreezeGuard frozen(mesh);
  CHECK(mesh.is_frozen());
  write_through_const(mesh);  // no check in the setter: the write goes through
  CHECK(mesh.vertex(0).position() == glm::dvec3(9, 9, 9));
}

#endif
