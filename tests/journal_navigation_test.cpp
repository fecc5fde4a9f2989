// Protects navigation and step bookkeeping: next/previous by kind, the redo future
// dropped by a new commit, pending changes, step fields, and memory proportional to change.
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

TEST_CASE("next and previous move by step kind", "[journal][navigation]") {
  Mesh m = grid_mesh(2, 2);
  Journal journal(m);
  using K = StepKind;
  const K kinds[] = {K::Phase, K::Operation, K::Operation, K::Iteration, K::Operation,
                     K::Phase, K::Operation, K::Iteration, K::Operation};
  for (K kind : kinds) {
    m.vertex(4).set_position(m.vertex(4).position() + glm::dvec3(0, 0, 1));
    journal.commit(step_kind_name(kind), kind);
  }
  journal.seek(0);
  Journal::Reader reader(journal);
  // Each move: kind, forward?, expected cursor after (unchanged when there is none).
  struct Move {
    K kind;
    bool forward;
    std::size_t cursor;
    bool found;
  };
  const Move moves[] = {
      {K::Phase, true, 1, true},
      {K::Phase, true, 6, true},
      {K::Phase, true, 6, false},
      {K::Iteration, true, 8, true},
      {K::Phase, false, 6, true},
      {K::Operation, false, 5, true},
      {K::Iteration, false, 4, true},
      {K::Phase, false, 1, true},
      {K::Phase, false, 1, false},
      {K::Operation, true, 2, true},
      {K::GarbageCollection, true, 2, false},
      {K::Explicit, false, 2, false},
  };
  for (const Move& move : moves) {
    INFO(step_kind_name(move.kind) << (move.forward ? " forward" : " back"));
    const bool found = move.forward ? journal.next(move.kind) : journal.previous(move.kind);
    CHECK(found == move.found);
    CHECK(journal.cursor() == move.cursor);
    CHECK(m.vertex(4).position().z == double(move.cursor));
    const bool reader_found = move.forward ? reader.next(move.kind) : reader.previous(move.kind);
    CHECK(reader_found == move.found);
    CHECK(reader.cursor() == move.cursor);
    CHECK(reader.mesh().vertex(4).position().z == double(move.cursor));
  }
  CHECK(journal.size() == 9);  // navigation committed nothing
}

TEST_CASE("committing after undo drops the redo future", "[journal][future]") {
  Mesh m = grid_mesh(3, 2);
  Journal journal(m);
  const std::vector<State> states = recorded_states(m, journal, 11, 5, false);
  Journal::Reader reader(journal);
  reader.seek(5);
  const std::size_t bytes_before = journal.bytes();
  const std::size_t dropped = journal.step(4)->bytes() + journal.step(5)->bytes();
  journal.undo();
  journal.undo();
  m.vertex(0).set_position({-1, -1, -1});
  CHECK(journal.commit("new future", StepKind::Operation) == 4);
  const StepPtr added = journal.step(4);
  CHECK(journal.size() == 4);
  CHECK(journal.bytes() == bytes_before - dropped + added->bytes());
  CHECK_FALSE(journal.redo());
  CHECK(added->label == "new future");
  const State new_end = state_of(m);
  journal.seek(3);
  CHECK(state_of(m) == states[3]);

  SECTION("a reader on a dropped step walks back over it first") {
    reader.seek(4);
    CHECK(reader.cursor() == 4);
    CHECK(reader.size() == 4);
    CHECK(state_of(reader.mesh()) == new_end);
    CHECK(reader.current() == added.get());
  }
}

TEST_CASE("pending changes: committed before navigation, or discarded", "[journal][pending]") {
  Mesh m = grid_mesh(2, 2);
  const State start = state_of(m);
  Journal journal(m);
  CHECK_FALSE(journal.has_pending_changes());

  SECTION("discarding puts records and sizes back without a step") {
    m.vertex(3).set_position({7, 7, 7});
    add_ear(m, m.boundary_loops().at(0));
    CHECK(journal.has_pending_changes());
    journal.discard_pending();
    CHECK_FALSE(journal.has_pending_changes());
    CHECK(journal.size() == 0);
    CHECK(state_of(m) == start);
  }
  SECTION("an allocation alone is a pending change") {
    m.new_face();
    CHECK(journal.has_pending_changes());
  }
  SECTION("undo commits pending changes as an explicit step, then undoes it") {
    m.vertex(3).set_position({7, 7, 7});
    const State moved = state_of(m);
    CHECK(journal.undo());
    CHECK(journal.size() == 1);
    CHECK(journal.cursor() == 0);
    CHECK(journal.step(1)->kind == StepKind::Explicit);
    CHECK(journal.step(1)->label == "uncommitted changes");
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == moved);
  }
}

TEST_CASE("steps carry label, kind, focus and validation status", "[journal][step]") {
  Mesh m = grid_mesh(2, 2);
  Journal journal(m);
  REQUIRE(flip(m.edge(2)));
  const std::vector<ElementRef> focus{{ElementKind::Edge, 2}};
  journal.commit("flip e2", StepKind::Operation, focus, StepStatus::Invalid, "next-cycle at h8");
  journal.commit("phase: smoothing", StepKind::Phase);  // a marker: an empty delta
  const StepPtr step = journal.step(1);
  CHECK(step->label == "flip e2");
  CHECK(step->kind == StepKind::Operation);
  CHECK(step->focus == focus);
  CHECK(step->status == StepStatus::Invalid);
  CHECK(step->message == "next-cycle at h8");
  CHECK(journal.step(2)->delta.records() == 0);
  CHECK_THROWS_AS(journal.step(0), InvalidInput);
  CHECK_THROWS_AS(journal.step(3), InvalidInput);
  CHECK(std::string(step_kind_name(StepKind::GarbageCollection)) == "garbage collection");
  CHECK(std::string(step_status_name(StepStatus::Valid)) == "valid");

  Journal::Reader reader(journal);
  CHECK(reader.current() == nullptr);
  reader.seek(1);
  REQUIRE(reader.current() != nullptr);
  CHECK(reader.current()->label == "flip e2");
  CHECK(&reader.step(1) == step.get());
  CHECK_THROWS_AS(reader.step(3), InvalidInput);
}

TEST_CASE("memory grows with what changed, not with mesh size", "[journal][bytes]") {
  Mesh m = grid_mesh(224, 224);  // 100,352 faces
  REQUIRE(m.n_faces() > 100'000);
  Journal journal(m);
  CHECK(journal.bytes() == 0);
  for (Index v : {10u, 500u, 20'000u, 30'000u, 50'000u}) m.vertex(v).set_position({1, 2, 3});
  journal.commit("move 5", StepKind::Operation);
  const StepPtr step = journal.step(1);
  CHECK(step->delta.records() == 5);
  CHECK(step->bytes() == sizeof(Step) + 5 * sizeof(RecordImage<VertexRecord>));
  CHECK(journal.bytes() == step->bytes());

  REQUIRE(flip(m.edge(30'001)));
  journal.commit("flip", StepKind::Operation, {{ElementKind::Edge, 30'001}});
  const StepDelta& delta = journal.step(2)->delta;
  CHECK(delta.halfedges().size() == 6);
  CHECK(delta.faces().size() == 2);
  CHECK(delta.vertices().size() <= 2);
  CHECK(journal.step(2)->bytes() < 1024);
}
