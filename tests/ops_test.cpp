// Protects the Ops dispatcher: it calls the configured track, records a journal step per
// operation, stops a broken operation in checked mode naming the invariant, and honours
// cancellation and the operation budget. For algorithms: direct writes (moves) become
// their own step, checked mode validates steps, collapse places the survivor, every call
// can be cancelled, and the algorithm's track is not the local operations' track. A mesh
// assigned over ops.mesh() is a direct write, and DirectWrites::PositionsOnly stops
// direct writes of anything but positions.
#include "assignment/ops.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <utility>

#include <catch2/catch.hpp>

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

// --- for algorithms: direct writes, placement, stopping, two tracks ---

namespace {

glm::dvec3 lifted(Vertex v) { return v.position() + glm::dvec3(0, 0, 0.01); }

bool stopped_for(const OpsStopped& stop, OpsStopped::Reason reason) {
  INFO(stop.what());
  return stop.reason() == reason;
}

}  // namespace

TEST_CASE("direct writes before an operation become their own step", "[ops][journal]") {
  Mesh mesh = icosphere(1);
  Journal journal(mesh);
  Ops ops(mesh, {.track = &reference_track(), .journal = &journal});

  SECTION("moves are counted by distinct vertex and undo apart from the operation") {
    for (Index i = 0; i < 12; ++i) ops.move(mesh.vertex(i), lifted(mesh.vertex(i)));
    ops.move(mesh.vertex(3), lifted(mesh.vertex(3)));  // a second move of v3
    const glm::dvec3 moved3 = mesh.vertex(3).position();
    const Edge e = first_interior_edge(mesh);
    REQUIRE(ops.split(e));
    REQUIRE(journal.size() == 2);
    CHECK(journal.step(1)->label == "moved 12 vertices");
    CHECK(journal.step(1)->kind == StepKind::Explicit);
    CHECK(journal.step(2)->label == "split " + to_string(e));
    CHECK(journal.step(2)->delta.vertices().size() <= 2);  // not the 12 moves
    CHECK(ops.moves() == 13);
    journal.undo();
    CHECK(mesh.n_vertices() == 42);
    CHECK(mesh.vertex(3).position() == moved3);
  }
  SECTION("other direct writes are named by what they wrote") {
    mesh.vertex(0).set_position({0, 0, 2});  // not through ops.move
    REQUIRE(ops.flip(first_interior_edge(mesh)));
    CHECK(journal.step(1)->label == "direct writes: 1 vertex");

    ops.move(mesh.vertex(5), lifted(mesh.vertex(5)));
    const Halfedge h = mesh.halfedge(40);
    h.set_next(h.next());  // rewrites h and its next's prev: two halfedge records
    ops.phase("next");
    CHECK(journal.step(3)->label == "moved 1 vertex; direct writes: 2 halfedges");
    CHECK(journal.step(4)->kind == StepKind::Phase);
  }
  SECTION("phase and iteration close pending moves first; step() takes the given label") {
    ops.move(mesh.vertex(1), lifted(mesh.vertex(1)));
    ops.move(mesh.vertex(2), lifted(mesh.vertex(2)));
    ops.iteration(1);
    ops.move(mesh.vertex(1), lifted(mesh.vertex(1)));
    ops.step("new positions");
    ops.step("nothing changed");  // an empty marker step
    REQUIRE(journal.size() == 4);
    CHECK(journal.step(1)->label == "moved 2 vertices");
    CHECK(journal.step(2)->label == "iteration 1");
    CHECK(journal.step(3)->label == "new positions");
    CHECK(journal.step(3)->delta.vertices().size() == 1);
    CHECK(journal.step(4)->delta.records() == 0);
  }
  SECTION("nothing pending: no extra step") {
    REQUIRE(ops.split(mesh.edge(0)));
    REQUIRE(ops.split(mesh.edge(7)));
    ops.phase("done");
    CHECK(journal.size() == 3);
  }
}

TEST_CASE("collapse with a position places the survivor within the collapse's step", "[ops]") {
  const glm::dvec3 target(0.1, 0.2, 0.3);
  SECTION("collapsed") {
    Mesh mesh = icosphere(1);
    const Mesh before = mesh;
    Journal journal(mesh);
    Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .checked = true});
    const Edge e = first_interior_edge(mesh);
    const std::string name = to_string(e);  // before it is erased
    const auto v = ops.collapse(e, target, "qem 0.02");
    REQUIRE(v);
    CHECK(v->position() == target);
    CHECK(mesh.n_vertices() == 41);
    REQUIRE(journal.size() == 1);
    CHECK(journal.step(1)->label == "collapse " + name + " (qem 0.02)");
    CHECK(journal.step(1)->status == StepStatus::Valid);
    CHECK(ops.moves() == 0);  // the placement is part of the operation
    journal.undo();
    CHECK(mesh.positions() == before.positions());
  }
  SECTION("refused: the mesh and every position stay") {
    Mesh mesh = tetrahedron();
    const Mesh before = mesh;
    Ops ops(mesh, {.track = &reference_track(), .checked = true});
    CHECK_FALSE(ops.collapse(mesh.edge(0), target));
    CHECK(ops.refusals() == 1);
    CHECK(mesh.positions() == before.positions());
  }
}

TEST_CASE("checked mode validates what a step closes", "[ops][checked]") {
  Mesh mesh = icosphere(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SECTION("a move to NaN stops at step(), which is journaled as invalid") {
    Journal journal(mesh);
    Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .checked = true});
    ops.move(mesh.vertex(1), lifted(mesh.vertex(1)));
    ops.step("smooth 1");
    CHECK(journal.step(1)->status == StepStatus::Valid);
    ops.move(mesh.vertex(7), {nan, 0, 0});
    try {
      ops.step("smooth 2");
      FAIL("the NaN position was not stopped");
    } catch (const OpsStopped& stop) {
      CHECK(stopped_for(stop, OpsStopped::Reason::InvariantBroken));
      CHECK_THAT(stop.what(), Catch::StartsWith("step \"smooth 2\"") &&
                                  Catch::Contains("finite-position at v7"));
      REQUIRE_FALSE(stop.culprits().empty());
      CHECK(stop.culprits()[0] == ElementRef{ElementKind::Vertex, 7});
    }
    REQUIRE(journal.size() == 2);
    CHECK(journal.step(2)->status == StepStatus::Invalid);
  }
  SECTION("broken connectivity written directly stops the next operation before it runs") {
    Ops ops(mesh, {.track = &reference_track(), .checked = true});  // no journal
    REQUIRE(ops.split(mesh.edge(0)));
    flip_missing_one_set_next(mesh, mesh.edge(20));
    try {
      ops.split(mesh.edge(5));
      FAIL("the broken direct writes were not stopped");
    } catch (const OpsStopped& stop) {
      CHECK(stopped_for(stop, OpsStopped::Reason::InvariantBroken));
      CHECK_THAT(stop.what(), Catch::StartsWith("step \"direct writes: ") &&
                                  Catch::Contains("after op #1) broke "));
    }
    CHECK(ops.operations() == 1);
  }
  SECTION("unchecked Ops does not validate steps") {
    Ops ops(mesh, {.track = &reference_track()});
    ops.move(mesh.vertex(7), {nan, 0, 0});
    CHECK_NOTHROW(ops.step("smooth"));
  }
  SECTION("a vertex of another mesh is refused") {
    Mesh other = icosphere(0);
    Ops ops(mesh, {.track = &reference_track(), .checked = true});
    CHECK_THROWS_WITH(ops.move(other.vertex(0), {0, 0, 0}),
                      "Ops::move: v0 belongs to another mesh");
    CHECK(other.vertex(0).position() == icosphere(0).vertex(0).position());
  }
}

TEST_CASE("moves, steps, phases and iterations honour cancellation and the budget", "[ops]") {
  Mesh mesh = icosphere(1);
  const Mesh before = mesh;
  SECTION("moves count toward the budget, one each, with operations") {
    Ops ops(mesh, {.track = &reference_track(), .budget = 4});
    REQUIRE(ops.split(mesh.edge(0)));
    for (Index i = 0; i < 3; ++i) ops.move(mesh.vertex(i), lifted(mesh.vertex(i)));
    const glm::dvec3 kept = mesh.vertex(3).position();
    try {
      ops.move(mesh.vertex(3), {0, 0, 0});
      FAIL("the budget was not enforced");
    } catch (const OpsStopped& stop) {
      CHECK(stopped_for(stop, OpsStopped::Reason::BudgetExhausted));
      CHECK_THAT(stop.what(), Catch::Contains("before moving v3"));
    }
    CHECK(mesh.vertex(3).position() == kept);
    CHECK(ops.moves() == 3);
    CHECK_NOTHROW(ops.iteration(1));  // markers consume nothing
    CHECK_THROWS_AS(ops.flip(mesh.edge(9)), OpsStopped);
  }
  SECTION("each call checks the flag") {
    std::atomic<bool> cancel = true;
    Journal journal(mesh);
    Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .cancel = &cancel});
    CHECK_THROWS_WITH(ops.move(mesh.vertex(2), {0, 0, 0}), "cancelled before moving v2");
    CHECK_THROWS_WITH(ops.phase("smooth"), "cancelled before phase \"smooth\"");
    CHECK_THROWS_WITH(ops.iteration(3), "cancelled before iteration 3");
    CHECK(mesh.positions() == before.positions());
    mesh.vertex(2).set_position({0, 0, 0});  // a direct write: its step is kept
    CHECK_THROWS_WITH(ops.step("new positions"), "cancelled after step \"new positions\"");
    REQUIRE(journal.size() == 1);
    CHECK(journal.step(1)->label == "new positions");
  }
  SECTION("a smoothing loop without local operations stops when cancelled from another thread") {
    std::atomic<bool> cancel = false;
    Ops ops(mesh, {.track = &reference_track(), .cancel = &cancel});
    std::thread viewer([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      cancel = true;
    });
    int iterations = 0;
    auto smooth_forever = [&] {
      for (;; ++iterations) {
        for (Vertex v : mesh.vertices()) ops.move(v, 0.999 * v.position());
        ops.step("smoothed");
      }
    };
    CHECK_THROWS_AS(smooth_forever(), OpsStopped);
    viewer.join();
    CHECK(ops.operations() == 0);
    CHECK(ops.moves() > 0);
  }
}

namespace {

// A student's algorithm (here a tiny one) that builds on local operations through Ops.
void split_and_flip_algorithm(Ops& ops, const LoopOptions&) {
  Mesh& mesh = ops.mesh();
  ops.phase("split");
  const auto v = ops.split(first_interior_edge(mesh));
  REQUIRE(v);
  ops.phase("flip");
  for (Halfedge h : v->outgoing())
    if (ops.flip(h.edge())) break;
  ops.phase("positions");
  ops.move(*v, lifted(*v));
  ops.step("new positions");
}

}  // namespace

TEST_CASE("the algorithm's track and the local operations' track are separate", "[ops][track]") {
  Mesh mesh = icosphere(1);
  Track student_algorithm = student_track();  // its local operations are stubs
  student_algorithm.loop_subdivide = &split_and_flip_algorithm;
  SECTION("a student's algorithm on the reference's local operations") {
    Journal journal(mesh);
    Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .checked = true});
    student_algorithm.loop_subdivide(ops, LoopOptions{});
    CHECK(ops.track().name == "reference");
    CHECK(ops.operations() == 2);
    CHECK(mesh.n_vertices() == 43);
    CHECK(validate(mesh).ok());
    CHECK(journal.step(journal.size())->label == "new positions");
  }
  SECTION("the same algorithm on its own track's stubs reaches them") {
    Ops ops(mesh, {.track = &student_algorithm});
    CHECK_THROWS_AS(student_algorithm.loop_subdivide(ops, LoopOptions{}), NotImplemented);
  }
}

// --- a mesh assigned over ops.mesh(), and what an algorithm may write itself ---

namespace {
// Loop's connectivity on a copy, by an Ops of its own: what a scheme could assign back.
Mesh split_on_a_copy(const Mesh& mesh) {
  Mesh copy = mesh;
  Ops own(copy, {.track = &reference_track()});
  REQUIRE(own.split(copy.edge(0)));
  return copy;
}
}  // namespace

TEST_CASE("a mesh assigned over ops.mesh() is a direct write of the whole mesh", "[ops][assign]") {
  Mesh mesh = icosphere(1);
  const Mesh before = mesh;
  Journal journal(mesh);
  {
    Ops ops(mesh, {.track = &reference_track(), .journal = &journal, .checked = true});
    MeshObserver* const recorder = mesh.observer();
    SECTION("journaled as its own step, undone through the journal") {
      mesh = split_on_a_copy(mesh);
      CHECK(mesh.observer() == recorder);  // not the copy's (it had none)
      CHECK(mesh.n_vertices() == 43);
      ops.step("new positions");
      REQUIRE(journal.size() == 2);
      CHECK(journal.step(1)->label == "mesh replaced");
      journal.undo();
      journal.undo();
      CHECK(mesh.n_vertices() == 42);
      CHECK(mesh.positions() == before.positions());
    }
    SECTION("checked mode validates all of it at the next step") {
      Mesh broken = mesh;
      flip_missing_one_set_next(broken, broken.edge(20));
      Mesh other = std::move(broken);
      std::swap(mesh, other);
      CHECK(mesh.observer() == recorder);
      CHECK(other.observer() == nullptr);
      try {
        ops.step("new positions");
        FAIL("the broken mesh assigned was not stopped");
      } catch (const OpsStopped& stop) {
        CHECK(stopped_for(stop, OpsStopped::Reason::InvariantBroken));
      }
    }
  }
  CHECK(mesh.observer() == &journal);
}

TEST_CASE("DirectWrites::PositionsOnly stops direct writes of anything but positions",
          "[ops][direct]") {
  Mesh mesh = icosphere(1);
  const bool checked = GENERATE(false, true);
  INFO((checked ? "checked" : "unchecked"));
  Ops ops(mesh, {.track = &reference_track(),
                 .checked = checked,
                 .direct_writes = DirectWrites::PositionsOnly});
  REQUIRE(ops.split(mesh.edge(0)));
  auto outside = [&](auto call, const std::string& writes) {
    try {
      call();
      FAIL("the direct writes were not stopped");
    } catch (const OpsStopped& stop) {
      CHECK(stopped_for(stop, OpsStopped::Reason::OutsideOps));
      CHECK(std::string(stop.what()) ==
            "changed connectivity outside Ops (direct writes after op #1: " + writes +
                "): connectivity changes only through Ops' operations");
    }
  };
  SECTION("positions, through ops.move or the setter, and the framework's operations") {
    ops.move(mesh.vertex(1), lifted(mesh.vertex(1)));
    mesh.vertex(2).set_position(lifted(mesh.vertex(2)));
    CHECK_NOTHROW(ops.step("new positions"));
    CHECK_NOTHROW(ops.insert_vertex(mesh.edge(3)));
    mesh.vertex(4).set_position(lifted(mesh.vertex(4)));
    CHECK_NOTHROW(ops.finish());
    CHECK_NOTHROW(ops.phase("done"));
  }
  SECTION("a halfedge written: the next operation does not run") {
    const Halfedge h = mesh.halfedge(40);
    h.set_next(h.next());
    outside([&] { ops.split(mesh.edge(5)); }, "2 halfedges");
    CHECK(ops.operations() == 1);
  }
  SECTION("allocation and a vertex's halfedge, at phase()") {
    mesh.new_vertex({0, 0, 0});
    mesh.vertex(3).set_halfedge(mesh.vertex(3).halfedge());
    outside([&] { ops.phase("positions"); }, "2 vertices");
  }
  SECTION("a face erased and the garbage collected, at step()") {
    mesh.erase(mesh.face(2));
    mesh.garbage_collection();
    outside([&] { ops.step("smooth"); }, "garbage collection, 1 face");
  }
  SECTION("a mesh assigned over ops.mesh() after the last step, at finish()") {
    const int how = GENERATE(0, 1, 2);
    INFO("assignment " << how);
    Mesh result = split_on_a_copy(mesh);
    if (how == 0) mesh = result;
    if (how == 1) mesh = std::move(result);
    if (how == 2) std::swap(mesh, result);
    outside([&] { ops.finish(); }, "the whole mesh replaced");
    CHECK_NOTHROW(ops.finish());  // reported once
  }
}
