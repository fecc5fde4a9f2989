// Session: interactive local operations with validation and undo, and algorithm runs on a
// worker thread stepped through a Journal::Reader (finished, thrown, cancelled, checked).

#include <catch2/catch.hpp>

#include "mesh/primitives.h"
#include "mesh/validate.h"
#include "viewer/core/session.h"
#include "viewer_test_support.h"

using namespace dgp;
using namespace dgp::viewer;
using dgp::viewer::test::same_records;

namespace {
RunRequest request(const char* algorithm, const Track& track, bool checked = false) {
  const Algorithm& a = algorithm_named(algorithm);
  return {&a, a.parameters, &track, checked};
}
}  // namespace

TEST_CASE("session edits: applied, undone, redone", "[viewer]") {
  const Mesh initial = icosphere(1);
  Session s{Mesh(initial)};
  s.select(ElementRef{ElementKind::Edge, 7});
  REQUIRE(s.apply(local_operation("flip"), reference_track()));
  CHECK(s.steps() == 1);
  CHECK(validate(s.mesh()).ok());
  CHECK_FALSE(same_records(s.mesh(), initial));
  CHECK(s.focus().size() == 2);  // the edge and the returned edge
  SECTION("undo restores the records exactly, redo reapplies") {
    const Mesh flipped = s.mesh();
    REQUIRE(s.undo());
    CHECK(same_records(s.mesh(), initial));
    REQUIRE(s.redo());
    CHECK(same_records(s.mesh(), flipped));
  }
  SECTION("a face operation takes the face of a selected halfedge") {
    s.select(ElementRef{ElementKind::Halfedge, 0});
    CHECK(s.apply(local_operation("extrude"), reference_track()));
    CHECK(s.mesh().n_faces() == initial.n_faces() + 3);
  }
  SECTION("an edge operation on a vertex says what it needs") {
    s.select(ElementRef{ElementKind::Vertex, 0});
    CHECK_FALSE(s.apply(local_operation("split"), reference_track()));
    CHECK_THAT(s.message().text, Catch::Contains("needs an edge"));
  }
}

TEST_CASE("session edits: a stub or a broken operation leaves the mesh as it was", "[viewer]") {
  const Mesh initial = icosphere(1);
  Session s{Mesh(initial)};
  s.select(ElementRef{ElementKind::Edge, 3});
  SECTION("the student's stub throws NotImplemented") {
    CHECK_FALSE(s.apply(local_operation("flip"), student_track()));
    CHECK_THAT(s.message().text, Catch::Contains("not implemented"));
    CHECK(s.message().level == MessageLevel::Error);
    CHECK(same_records(s.mesh(), initial));
  }
  SECTION("a flip that breaks the next-cycle is undone and its culprits shown") {
    CHECK_FALSE(s.apply(local_operation("flip"), test::broken_track()));
    CHECK_THAT(s.message().text, Catch::Contains("broke") && Catch::Contains("undone"));
    CHECK(same_records(s.mesh(), initial));
    CHECK_FALSE(s.culprits().empty());
    REQUIRE(s.redo());  // the broken result stays inspectable
    CHECK_FALSE(validate(s.mesh()).ok());
    CHECK(s.current()->status == StepStatus::Invalid);
  }
}

TEST_CASE("session runs: stepped while and after the worker runs", "[viewer]") {
  const Mesh initial = grid(8, 8);
  Session s{Mesh(initial)};
  RunRequest r = request("random_local_operations", reference_track());
  set_parameter(r.parameters, "count", "200");
  s.start_run(r);
  REQUIRE(s.run()->wait(30));
  CHECK(s.poll_run());
  CHECK(s.run()->outcome().status == RunStatus::Finished);
  CHECK_THAT(s.message().text, Catch::Contains("finished"));
  REQUIRE(s.steps() > 100);
  SECTION("seeking to the end and back to 0 returns the input exactly") {
    s.seek(s.steps());
    CHECK(validate(s.mesh()).ok());
    s.seek(0);
    CHECK(same_records(s.mesh(), initial));
  }
  SECTION("next iteration lands on an iteration marker, previous phase on the phase") {
    REQUIRE(s.next(StepKind::Iteration));
    CHECK(s.current()->kind == StepKind::Iteration);
    CHECK_THAT(s.step_label(), Catch::Contains("iteration 1"));
    s.seek(s.steps());
    REQUIRE(s.previous(StepKind::Phase));
    CHECK_THAT(s.step_label(), Catch::Contains("random local operations"));
  }
  SECTION("an operation step has its label and focus") {
    s.seek(3);
    CHECK(s.current()->kind == StepKind::Operation);
    CHECK_FALSE(s.focus().empty());
  }
  SECTION("undo and redo walk the run's timeline") {
    s.seek(10);
    REQUIRE(s.undo());
    CHECK(s.cursor() == 9);
    REQUIRE(s.redo());
    CHECK(s.cursor() == 10);
  }
  SECTION("an edit after the run starts an edit history from the step shown") {
    s.seek(2);
    const Mesh shown = s.mesh();
    s.select(ElementRef{ElementKind::Edge, 0});
    s.apply(local_operation("split"), reference_track());
    CHECK(s.run() == nullptr);
    REQUIRE(s.undo());
    CHECK(same_records(s.mesh(), shown));
  }
}

TEST_CASE("session runs that throw, never end, or break the mesh", "[viewer]") {
  Session s{grid(6, 6)};
  SECTION("the student's stubs throw: the run ends, the mesh stays inspectable") {
    s.start_run(request("random_local_operations", student_track()));
    REQUIRE(s.run()->wait(10));
    CHECK(s.run()->outcome().status == RunStatus::Threw);
    CHECK_THAT(s.run()->outcome().message, Catch::Contains("not implemented"));
    s.seek(s.steps());
    CHECK(validate(s.mesh()).ok());
  }
  SECTION("throws after some flips: those steps can still be stepped") {
    s.start_run(request("throws_after", reference_track()));
    REQUIRE(s.run()->wait(10));
    CHECK(s.run()->outcome().status == RunStatus::Threw);
    CHECK(s.steps() >= 10);
    s.seek(s.steps());
    s.step(-5);
    CHECK(s.cursor() == s.steps() - 5);
  }
  SECTION("a run that never ends is stepped while it runs, then cancelled") {
    s.start_run(request("never_ends", reference_track()));
    for (int i = 0; i < 500 && s.steps() < 5; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE(s.steps() >= 5);
    s.seek(4);
    CHECK(s.cursor() == 4);
    CHECK(s.running());
    s.cancel_run();
    REQUIRE(s.run()->wait(5));
    CHECK(s.run()->outcome().status == RunStatus::Cancelled);
  }
  SECTION("checked mode stops at the first broken operation with its culprits") {
    s.start_run(request("random_local_operations", test::broken_track(), true));
    REQUIRE(s.run()->wait(10));
    const RunOutcome outcome = s.run()->outcome();
    REQUIRE(outcome.status == RunStatus::InvariantBroken);
    CHECK_THAT(outcome.message, Catch::Contains("flip_edge") && Catch::Contains("broke"));
    s.seek(s.steps());
    CHECK(s.current()->status == StepStatus::Invalid);
    CHECK_FALSE(s.culprits().empty());
  }
}

TEST_CASE("side by side: the first step where two runs differ", "[viewer]") {
  Session a{grid(6, 6)}, b{grid(6, 6)};
  RunRequest r = request("random_local_operations", reference_track());
  set_parameter(r.parameters, "count", "60");
  a.start_run(r);
  b.start_run(r);
  REQUIRE(a.run()->wait(10));
  REQUIRE(b.run()->wait(10));
  a.seek(a.steps()), b.seek(b.steps());
  std::size_t checked = 0;
  CHECK_FALSE(first_divergence(a, b, checked));  // deterministic: the same steps
  CHECK(checked == a.steps());
  Session c{grid(6, 6)};
  c.start_run(request("random_local_operations", student_track()));
  REQUIRE(c.run()->wait(10));
  c.seek(c.steps());
  checked = 0;
  const auto at = first_divergence(a, c, checked);
  REQUIRE(at);
  CHECK(*at >= 1);
}

TEST_CASE("A2 in the viewer: Up/Down jump between a level's phases", "[viewer][A2]") {
  Session s{icosphere(0)};
  RunRequest r = request("loop_subdivide", reference_track());
  set_parameter(r.parameters, "levels", "1");
  s.start_run(r);
  REQUIRE(s.run()->wait(30));
  s.poll_run();
  REQUIRE(s.run()->outcome().status == RunStatus::Finished);
  s.seek(s.steps());
  CHECK(s.mesh().n_vertices() == 42);
  s.seek(0);
  const auto phase_label = [&] { return s.current() ? s.current()->label : std::string(); };
  REQUIRE(s.next(StepKind::Phase));
  CHECK(phase_label() == "split edges");
  const std::size_t splits = s.cursor();
  REQUIRE(s.next(StepKind::Phase));
  CHECK(phase_label() == "flip new edges");
  CHECK(s.cursor() == splits + 30 + 1);  // one step per split edge, then the marker
  REQUIRE(s.next(StepKind::Phase));
  CHECK(phase_label() == "new positions");
  s.step(1);
  CHECK_THAT(s.step_label(), Catch::Contains("new positions"));
  REQUIRE(s.previous(StepKind::Phase));
  CHECK(phase_label() == "new positions");  // the marker itself
  REQUIRE(s.previous(StepKind::Phase));
  CHECK(phase_label() == "flip new edges");
}

TEST_CASE("A2 side by side: the same scheme matches, another track diverges", "[viewer][A2]") {
  RunRequest r = request("catmull_clark_subdivide", reference_track());
  Session a{cube()}, b{cube()};
  a.start_run(r);
  b.start_run(r);
  REQUIRE(a.run()->wait(30));
  REQUIRE(b.run()->wait(30));
  a.seek(a.steps()), b.seek(b.steps());
  std::size_t checked = 0;
  CHECK_FALSE(first_divergence(a, b, checked));
  CHECK(checked == a.steps());
  CHECK(a.mesh().n_vertices() == 26);
  // The student's stub on the reference's local operations: ends at once, so diverges at 1.
  Session c{cube()};
  RunRequest stub = r;
  stub.track = &student_track();
  stub.ops_track = &reference_track();
  c.start_run(stub);
  REQUIRE(c.run()->wait(30));
  c.poll_run();
  CHECK_THAT(c.message().text, Catch::Contains("handout A2 §3"));
  checked = 0;
  CHECK(first_divergence(a, c, checked) == std::optional<std::size_t>(1));
}
