// A failed graded test replayed in the viewer (viewer/core/replay.h): the test's own
// operations, addressed by position as the runner addresses them, one iteration marker
// before each, and a stop just before the failing one with its element selected.

#include <catch2/catch.hpp>

#include "assignment/track.h"
#include "mesh/primitives.h"
#include "viewer/core/replay.h"
#include "viewer_test_support.h"

using namespace dgp;
using namespace dgp::viewer;

namespace {

grader::OperationSpec edge_op(const Mesh& mesh, grader::LocalOp kind, Index e) {
  const Halfedge h = mesh.edge(e).halfedge();
  return {kind, h.vertex().position(), h.tip().position(), glm::dvec3(0.0), {}};
}

// Flip e0, split e5, flip e9 of an icosphere: three operations, none refused.
grader::Task with_operations(std::vector<grader::OperationSpec> operations,
                             const std::string& track) {
  grader::Task task;
  task.test = "A1.viewer.replay";
  task.part = grader::kLocalOpsPart;
  task.track = track;
  grader::set_local_ops_task(task, {1e-9, std::move(operations)});
  return task;
}

grader::Task three_operations(const Mesh& mesh, const std::string& track) {
  return with_operations({edge_op(mesh, grader::local_op("flip_edge"), 0),
                          edge_op(mesh, grader::local_op("split_edge"), 5),
                          edge_op(mesh, grader::local_op("flip_edge"), 9)},
                         track);
}

grader::OperationSpec operation(const grader::Task& task, std::size_t k) {
  return grader::local_ops_task(task).operations.at(k);
}

void run_to_end(Session& s, const grader::Task& task, const Track& track) {
  s.start_run({&replay_algorithm(task), {}, &track, true});
  REQUIRE(s.run()->wait(30));
  s.poll_run();
}

// The selected edge joins the positions the operation names, in either direction.
bool selects(const Session& s, const grader::OperationSpec& op) {
  if (!s.selection || s.selection->kind != ElementKind::Edge) return false;
  const Halfedge h = s.mesh().edge(s.selection->index).halfedge();
  const glm::dvec3 a = h.vertex().position(), b = h.tip().position();
  return (a == op.from && b == op.to) || (a == op.to && b == op.from);
}

}  // namespace

TEST_CASE("replay: the test's operations, stopped before the one asked for", "[viewer]") {
  const Mesh input = icosphere(1);
  const grader::Task task = three_operations(input, "reference");
  Session s{Mesh(input)};
  run_to_end(s, task, reference_track());
  CHECK(s.run()->outcome().status == RunStatus::Finished);
  CHECK(s.run()->outcome().operations == 3);
  SECTION("before operation 2: the flip done, the split not yet, its edge selected") {
    REQUIRE(stop_before_operation(s, task, 2));
    CHECK(s.mesh().n_vertices() == input.n_vertices());
    CHECK(s.step_label().find("iteration 2") != std::string::npos);
    CHECK(selects(s, operation(task, 1)));
    CHECK(s.message().text.find("stopped before operation #2 (split") != std::string::npos);
  }
  SECTION("before operation 3: the split is in the mesh") {
    REQUIRE(stop_before_operation(s, task, 3));
    CHECK(s.mesh().n_vertices() == input.n_vertices() + 1);
    CHECK(selects(s, operation(task, 2)));
  }
  SECTION("an operation the test does not have: false, at the last step") {
    CHECK_FALSE(stop_before_operation(s, task, 4));
    CHECK_FALSE(stop_before_operation(s, task, 0));
  }
}

TEST_CASE("replay: a failing operation ends the run with the runner's message", "[viewer]") {
  const Mesh input = icosphere(1);
  const grader::Task task = three_operations(input, "student");
  Session s{Mesh(input)};
  run_to_end(s, task, student_track());  // the stubs: the first flip is not implemented
  CHECK(s.run()->outcome().status == RunStatus::Threw);
  CHECK(s.run()->outcome().message.find("flip_edge is not implemented yet") != std::string::npos);
  REQUIRE(stop_before_operation(s, task, 1));
  CHECK(selects(s, operation(task, 0)));
  CHECK(s.message().text.find("the run ended: ") != std::string::npos);
}

TEST_CASE("replay: a flip that breaks the mesh at operation 3 is shown as Ops reports it",
          "[viewer]") {
  const Mesh input = icosphere(1);
  const grader::Task task = with_operations({edge_op(input, grader::local_op("split_edge"), 5),
                                             edge_op(input, grader::local_op("split_edge"), 20),
                                             edge_op(input, grader::local_op("flip_edge"), 9)},
                                            "broken");
  Session s{Mesh(input)};
  run_to_end(s, task, dgp::viewer::test::broken_track());
  CHECK(s.run()->outcome().status == RunStatus::InvariantBroken);
  CHECK_FALSE(s.run()->outcome().culprits.empty());
  CHECK(s.run()->outcome().operations == 3);
  REQUIRE(stop_before_operation(s, task, 3));
  CHECK(s.mesh().n_vertices() == input.n_vertices() + 2);
  CHECK(selects(s, operation(task, 2)));
  CHECK(s.message().text.find("the run ended: op #3 flip_edge") != std::string::npos);
}
