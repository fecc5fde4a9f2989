// Protects undo, redo and seek: every record restored bit for bit, large steps,
// allocation and erasure inside steps, and garbage collection as a recorded step.
#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include <catch2/catch.hpp>

#include "journal/journal.h"
#include "journal_test_support.h"
#include "mesh/errors.h"

using namespace dgp;
using namespace dgp::test;

TEST_CASE("undo and redo restore every record bit for bit", "[journal][undo]") {
  Mesh m = grid_mesh(4, 4);
  const State start = state_of(m);
  Journal journal(m);
  std::vector<State> states{start};
  auto commit = [&](const char* label) {
    journal.commit(label, StepKind::Operation);
    states.push_back(state_of(m));
  };
  m.vertex(6).set_position({0.3, 0.2, 0.1});
  commit("move v6");
  REQUIRE(flip(m.edge(10)));
  commit("flip e10");
  add_ear(m, m.boundary_loops().at(0));
  commit("ear");
  punch_hole(m, m.face(7));
  commit("hole f7");
  for (int k = 0; k < 5; ++k) m.vertex(12).set_position({0.0, 0.0, double(k)});
  commit("move v12 five times");
  m.erase(m.new_edge(m.vertex(0), m.vertex(24)).edge());
  m.erase(m.new_vertex({9, 9, 9}));
  commit("allocate and erase");
  REQUIRE(journal.size() == 6);

  SECTION("a record written many times in a step keeps its first before-image") {
    const StepPtr step = journal.step(5);
    REQUIRE(step->delta.vertices().size() == 1);
    CHECK(step->delta.vertices()[0].before.position == start.positions[12]);
    CHECK(step->delta.vertices()[0].after.position == glm::dvec3(0, 0, 4));
  }
  SECTION("undo all the way gives the initial records, redo gives the final ones") {
    while (journal.undo()) {
    }
    CHECK(journal.cursor() == 0);
    CHECK(state_of(m) == start);
    CHECK(state_of(journal.initial()) == start);
    while (journal.redo()) {
    }
    CHECK(journal.cursor() == 6);
    CHECK(state_of(m) == states.back());
  }
  SECTION("each undo and redo lands on the state recorded there") {
    for (std::size_t k = states.size() - 1; k > 0; --k) {
      REQUIRE(journal.undo());
      CHECK(state_of(m) == states[k - 1]);
    }
    CHECK_FALSE(journal.undo());
    for (std::size_t k = 1; k < states.size(); ++k) {
      REQUIRE(journal.redo());
      CHECK(state_of(m) == states[k]);
    }
    CHECK_FALSE(journal.redo());
  }
}

TEST_CASE("a large step saves each record once, with its first before-image", "[journal][undo]") {
  Mesh m = grid_mesh(10, 10);
  const State start = state_of(m);
  Journal journal(m);
  for (int pass = 0; pass < 3; ++pass)
    for (Index v = 0; v < 100; ++v) m.vertex(v).set_position({double(pass), double(v), 0.0});
  journal.commit("move 100 vertices three times", StepKind::Operation);
  const StepDelta& delta = journal.step(1)->delta;
  REQUIRE(delta.vertices().size() == 100);
  for (const auto& image : delta.vertices()) {
    CHECK(image.before.position == start.positions[image.index]);
    CHECK(image.after.position == glm::dvec3(2.0, double(image.index), 0.0));
  }
  journal.undo();
  CHECK(state_of(m) == start);
}

TEST_CASE("seek reaches every recorded state, for the writer and a reader", "[journal][seek]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  INFO("seed " << seed);
  Mesh m = grid_mesh(6, 5);
  Journal journal(m);
  const std::vector<State> states = recorded_states(m, journal, seed, 150, true);
  REQUIRE(journal.size() == 150);
  std::vector<std::size_t> order(states.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Journal::Reader reader(journal);
  for (std::size_t k : order) {
    INFO("step " << k);
    journal.seek(k);
    CHECK(journal.cursor() == k);
    CHECK(state_of(m) == states[k]);
    reader.seek(k);
    CHECK(reader.cursor() == k);
    CHECK(state_of(reader.mesh()) == states[k]);
  }
  CHECK_THROWS_AS(journal.seek(151), InvalidInput);
  reader.seek(10'000);  // a reader clamps
  CHECK(reader.cursor() == 150);
}

TEST_CASE("allocation and erasure inside steps", "[journal][allocation]") {
  Mesh m = grid_mesh(2, 2);
  const State start = state_of(m);
  const Sizes before = sizes_of(m);
  Journal journal(m);

  SECTION("allocated records have only after-images and vanish on undo") {
    add_ear(m, m.boundary_loops().at(0));
    journal.commit("ear", StepKind::Operation);
    const State after = state_of(m);
    const StepDelta& delta = journal.step(1)->delta;
    CHECK(delta.before() == before);
    CHECK(delta.after() == Sizes{before.vertices + 1, before.edges + 2, before.faces + 1});
    std::size_t allocated = 0;
    for (const auto& image : delta.halfedges()) allocated += image.index >= 2 * before.edges;
    CHECK(allocated == 4);
    CHECK(delta.faces().size() == 1);  // only the new face
    journal.undo();
    CHECK(sizes_of(m) == before);
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == after);
  }
  SECTION("erasure changes live counts, not slots, and undo revives") {
    const Halfedge dangling = m.new_edge(m.vertex(0), m.vertex(8));
    const Vertex lone = m.new_vertex({5, 5, 5});
    journal.commit("allocate", StepKind::Operation);
    const State allocated = state_of(m);
    m.erase(dangling.edge());
    m.erase(lone);
    punch_hole(m, m.face(3));
    journal.commit("erase", StepKind::Operation);
    const State erased = state_of(m);
    CHECK(m.n_edges() == allocated.live_edges - 1);
    CHECK(m.n_vertices() == allocated.live_vertices - 1);
    CHECK(m.n_faces() == allocated.live_faces - 1);
    CHECK(sizes_of(m) == journal.step(1)->delta.after());
    journal.undo();
    CHECK(state_of(m) == allocated);
    journal.undo();
    CHECK(state_of(m) == start);
    journal.seek(2);
    CHECK(state_of(m) == erased);
  }
  SECTION("an element allocated and erased in one step") {
    m.erase(m.new_vertex({1, 2, 3}));
    journal.commit("born erased", StepKind::Operation);
    CHECK(m.vertex_slots() == before.vertices + 1);
    CHECK(m.n_vertices() == start.live_vertices);
    const State after = state_of(m);
    journal.undo();
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == after);
  }
}

TEST_CASE("garbage collection is a recorded step, undone and redone", "[journal][gc]") {
  Mesh m = grid_mesh(3, 3);
  std::vector<State> states{state_of(m)};
  Journal journal(m);
  punch_hole(m, m.face(2));
  m.erase(m.new_vertex({4, 4, 4}));
  journal.commit("hole", StepKind::Operation);
  states.push_back(state_of(m));
  m.vertex(5).set_position({0.5, 0.5, 0.5});  // left pending: committed before the collection
  states.push_back(state_of(m));
  m.garbage_collection();
  states.push_back(state_of(m));
  REQUIRE(journal.size() == 3);
  CHECK(journal.step(2)->kind == StepKind::Explicit);
  const StepPtr gc = journal.step(3);
  CHECK(gc->kind == StepKind::GarbageCollection);
  const std::size_t edges = states[0].halfedges.size() / 2;
  CHECK(gc->delta.before() == Sizes{17, edges, 18});
  CHECK(gc->delta.after() == Sizes{16, edges, 17});
  CHECK_FALSE(journal.has_pending_changes());

  journal.undo();
  CHECK(state_of(m) == states[2]);  // erased slots are back, erased counts too
  journal.redo();
  CHECK(state_of(m) == states[3]);

  SECTION("edits after the collection; the writer and a reader seek across it both ways") {
    std::vector<State> later = recorded_states(m, journal, 7, 40, false);
    states.insert(states.end(), later.begin() + 1, later.end());
    REQUIRE(states.size() == journal.size() + 1);
    Journal::Reader reader(journal);
    for (std::size_t k : {43, 0, 3, 2, 43, 1, 4, 3}) {
      INFO("step " << k);
      journal.seek(k);
      reader.seek(k);
      CHECK(state_of(m) == states[k]);
      CHECK(state_of(reader.mesh()) == states[k]);
    }
  }
}

TEST_CASE("assigning a whole mesh is a recorded step, undone and redone", "[journal][assign]") {
  // The observer belongs to the Mesh object: assignment keeps it and is told, so a result
  // assigned over an observed mesh is journaled like any write.
  Mesh m = grid_mesh(3, 3);
  std::vector<State> states{state_of(m)};
  Journal journal(m);
  m.vertex(5).set_position({0.5, 0.5, 0.5});  // left pending: committed before the assignment
  states.push_back(state_of(m));
  m = grid_mesh(2, 5);  // a move assignment, to other sizes
  states.push_back(state_of(m));
  const Mesh larger = grid_mesh(5, 4);
  m = larger;  // a copy assignment
  states.push_back(state_of(m));
  Mesh other = grid_mesh(1, 1);
  const State other_before = state_of(other);
  std::swap(m, other);
  states.push_back(state_of(m));
  CHECK(state_of(m) == other_before);
  CHECK(state_of(other) == states[3]);

  CHECK(m.observer() == &journal);
  CHECK(other.observer() == nullptr);
  REQUIRE(journal.size() == 4);
  CHECK(journal.step(1)->kind == StepKind::Explicit);  // the pending move
  for (std::size_t k = 2; k <= 4; ++k) {
    CHECK(journal.step(k)->label == "mesh replaced");
    CHECK(journal.step(k)->kind == StepKind::Explicit);
  }
  CHECK(journal.step(2)->delta.after() == Sizes{18, 37, 20});
  CHECK_FALSE(journal.has_pending_changes());

  Journal::Reader reader(journal);
  for (std::size_t k : {3, 0, 4, 1, 2, 4, 0}) {
    INFO("step " << k);
    journal.seek(k);
    reader.seek(k);
    CHECK(state_of(m) == states[k]);
    CHECK(state_of(reader.mesh()) == states[k]);
  }
  journal.seek(4);
  while (journal.undo()) {
  }
  CHECK(state_of(m) == states[0]);
}

TEST_CASE("a move out of an observed mesh copies it and carries no observer", "[journal][assign]") {
  Mesh m = grid_mesh(2, 2);
  const State before = state_of(m);
  Journal journal(m);
  Mesh taken(std::move(m));
  CHECK(taken.observer() == nullptr);
  CHECK(state_of(taken) == before);
  CHECK(state_of(m) == before);  // the journal's mesh did not lose its storage unseen
  Mesh target = grid_mesh(1, 1);
  target = std::move(m);
  CHECK(target.observer() == nullptr);
  CHECK(state_of(m) == before);
  CHECK_FALSE(journal.has_pending_changes());
  CHECK(journal.size() == 0);
}
