// Protects the Ops dispatcher: it calls the configured track, records a journal step per
// operation, stops a broken operation in checked mode naming the invariant, and honours
// cancellation and the operation budget.
#include <atomic>

#include <catch2/catch.hpp>

#include "assignment/ops.h"
#include "mesh/primitives.h"
#include "mesh/validate.h"

using namespace dgp;

namespace {

Edge first_interior_edge(Mesh& mesh) {
  for (Edge e : mesh.edges())
    if (!e.is_boundary()) return e;
  FAIL("no interior edge");
  return {};
}

// A triangle flip written like a student's, with one set_next forgotten: t1 keeps its old
// next, so the cycle of the first new face does not close.
std::optional<Edge> flip_missing_one_set_next(Mesh&, Edge e) {
  const Halfedge h = e.halfedge(), h1 = h.next(), h2 = h1.next();
  const Halfedge t = h.twin(), t1 = t.next(), t2 = t1.next();
  const Vertex a = h.vertex(), b = t.vertex(), c = h2.vertex(), d = t2.vertex();
  const Face f0 = h.face(), f1 = t.face();
  h.set_next(h2), h2.set_next(t1);  // t1.set_next(h) forgotten
  t.set_next(t2), t2.set_next(h1), h1.set_next(t);
  h.set_vertex(d), t.set_vertex(c);
  t1.set_face(f0), h1.set_face(f1);
  f0.set_halfedge(h), f1.set_halfedge(t);
  if (a.halfedge() == h) a.set_halfedge(t1);
  if (b.halfedge() == t) b.set_halfedge(h1);
  return e;
}

}  // namespace

TEST_CASE("Ops calls the configured track and journals each operation", "[ops]") {
  Mesh mesh = icosphere(1);
  Journal journal(mesh);
  Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .checked = true});
  ops.phase("splits");
  const Edge e = first_interior_edge(mesh);
  const auto v = ops.split(e, "test");
  REQUIRE(v);
  CHECK(mesh.n_vertices() == 43);
  REQUIRE(journal.size() == 2);
  const Step& step = *journal.step(2);
  CHECK(step.label == "split " + to_string(e) + " (test)");
  CHECK(step.kind == StepKind::Operation);
  CHECK(step.status == StepStatus::Valid);
  CHECK(step.focus.size() == 2);
  CHECK(journal.step(1)->kind == StepKind::Phase);
  CHECK(validate(mesh).ok());

  SECTION("a refusal records no step and leaves the counts") {
    Mesh open = grid(2, 2);
    Ops open_ops(open, {.track = &reference_track(), .checked = true});
    Edge boundary;
    for (Edge g : open.edges())
      if (g.is_boundary()) boundary = g;
    CHECK_FALSE(open_ops.flip(boundary));
    CHECK(open_ops.operations() == 1);
    CHECK(open_ops.refusals() == 1);
  }
}

TEST_CASE("checked mode stops the operation that broke an invariant", "[ops][checked]") {
  Mesh mesh = icosphere(1);
  Journal journal(mesh);
  Track broken = reference_track();
  broken.flip_edge = &flip_missing_one_set_next;
  Ops ops(mesh, {.track = &broken, .journal = &journal, .checked = true});
  for (int i = 0; i < 3; ++i) REQUIRE(ops.split(mesh.edge(Index(3 * i))));
  const Edge e = mesh.edge(20);
  REQUIRE_FALSE(e.is_boundary());
  try {
    ops.flip(e);
    FAIL("the broken flip was not stopped");
  } catch (const OpsStopped& stop) {
    INFO(stop.what());
    CHECK(stop.reason() == OpsStopped::Reason::InvariantBroken);
    CHECK_THAT(stop.what(), Catch::StartsWith("op #4 flip_edge(e20) broke next-"));
    CHECK_FALSE(stop.culprits().empty());
  }
  REQUIRE(journal.size() == 4);
  CHECK(journal.step(4)->status == StepStatus::Invalid);
  CHECK_FALSE(validate(mesh).ok());
}

TEST_CASE("Ops honours the operation budget and cancellation", "[ops]") {
  Mesh mesh = icosphere(1);
  SECTION("budget") {
    Ops ops(mesh, {.track = &reference_track(), .budget = 2});
    REQUIRE(ops.split(mesh.edge(0)));
    REQUIRE(ops.split(mesh.edge(5)));
    CHECK_THROWS_MATCHES(ops.split(mesh.edge(9)), OpsStopped,
                         Catch::Predicate<OpsStopped>([](const OpsStopped& s) {
                           return s.reason() == OpsStopped::Reason::BudgetExhausted;
                         }));
    CHECK(mesh.n_vertices() == 44);
  }
  SECTION("cancellation") {
    std::atomic<bool> cancel = false;
    Ops ops(mesh, {.track = &reference_track(), .cancel = &cancel});
    REQUIRE(ops.split(mesh.edge(0)));
    cancel = true;
    CHECK_THROWS_WITH(ops.split(mesh.edge(5)), Catch::StartsWith("cancelled before op #2"));
    CHECK(mesh.n_vertices() == 43);
  }
}

TEST_CASE("a stub's NotImplemented passes through Ops cleanly", "[ops]") {
  Mesh mesh = icosphere(0);
  const Mesh before = mesh;
  Journal journal(mesh);
  Ops ops(mesh, {.track = &student_track(), .journal = &journal, .checked = true});
  CHECK_THROWS_AS(ops.flip(mesh.edge(0)), NotImplemented);
  CHECK(journal.size() == 0);
  CHECK(validate(mesh).ok());
}

TEST_CASE("Ops restores the mesh's observer when it ends", "[ops]") {
  Mesh mesh = icosphere(0);
  Journal journal(mesh);
  MeshObserver* const observer = mesh.observer();
  { Ops ops(mesh, {.track = &reference_track(), .journal = &journal}); }
  CHECK(mesh.observer() == observer);
}
