// The judge and the runner's driver, in process: each way a result can differ from the
// reference's is told in plain words, and legitimate differences (another v.halfedge(),
// another numbering) are not charged.

#include "grader/parts/a1_local_ops_judge.h"

#include <catch2/catch.hpp>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/raw_dump.h"
#include "grader/runner.h"

namespace dgp::grader {
namespace {

TestCase find(const std::string& id) {
  for (TestCase& test : catalog()) {
    if (test.id == id) return std::move(test);
  }
  FAIL("no test " << id);
  return {};
}

// A test, its input and expected results, and the reference's own run as "yours".
struct Case {
  TestCase test;
  Mesh input;
  Expected expected;
  LocalOpsResult yours;
  Mesh your_mesh;

  explicit Case(const std::string& id, const std::string& track = "reference") : test(find(id)) {
    input = make_input(test);
    expected = compute_expected(test, input);
    your_mesh = input;
    yours = execute_local_ops(make_task(test, input, expected.operations, track), your_mesh);
  }
  Verdict judge() const { return judge_local_ops(test, input, expected, yours, your_mesh); }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("the reference's own result passes", "[grader][judge]") {
  for (const char* id :
       {"A1.split.interior", "A1.flip.boundary_refused", "A1.triangulate.chord_refused",
        "A1x.extrude.triangle", "A1.collapse.random_icosphere"}) {
    INFO(id);
    const Verdict verdict = Case(id).judge();
    CHECK(verdict.passed);
    CHECK(verdict.details.empty());
  }
}

TEST_CASE("another v.halfedge() and another numbering are not charged", "[grader][judge]") {
  Case c("A1.split.interior");
  const Vertex m = c.your_mesh.vertex(c.yours.outcomes[0].element->index);
  REQUIRE_FALSE(m.is_boundary());
  m.set_halfedge(m.halfedge().twin().next());  // another outgoing halfedge: still valid
  CHECK(c.judge().passed);
  const Remap remap = c.your_mesh.garbage_collection();
  c.yours.outcomes[0].element->index = remap.vertex[c.yours.outcomes[0].element->index];
  CHECK(c.judge().passed);
}

TEST_CASE("a refusal where the reference operated, and the converse, are named",
          "[grader][judge]") {
  Case c("A1.split.interior");
  c.yours.outcomes[0] = {OutcomeStatus::Refused, std::nullopt, ""};
  c.your_mesh = c.input;
  Verdict verdict = c.judge();
  CHECK_FALSE(verdict.passed);
  CHECK(verdict.reason == "refused, reference did not");
  CHECK(contains(verdict.details, "split the edge between ("));
  CHECK(contains(verdict.details, "the reference returned a vertex at ("));

  Case r("A1.flip.boundary_refused");
  r.yours.outcomes[0] = {OutcomeStatus::Returned, ReturnedElement{ElementKind::Edge, 0, {}}, ""};
  verdict = r.judge();
  CHECK(verdict.reason == "did not refuse");
  CHECK(contains(verdict.details, "expected a refusal (rule 1: a boundary edge), yours returned"));
}

TEST_CASE("the wrong returned element, a moved vertex and a broken mesh fail", "[grader][judge]") {
  SECTION("wrong element") {
    Case c("A1.split.interior");
    c.yours.outcomes[0].element->positions[0] += glm::dvec3(0.01, 0, 0);
    CHECK(c.judge().reason == "returned the wrong element");
  }
  SECTION("moved vertex") {
    Case c("A1.split.interior");
    const Vertex m = c.your_mesh.vertex(c.yours.outcomes[0].element->index);
    const Vertex other = m.halfedge().tip();
    other.set_position(other.position() + glm::dvec3(0, 0, 1e-3));
    const Verdict verdict = c.judge();
    CHECK(verdict.reason == "mesh differs");
    CHECK_FALSE(verdict.details.empty());
  }
  SECTION("broken mesh") {
    Case c("A1.split.interior");
    HalfedgeRecord record = c.your_mesh.halfedge_record(0);
    record.next = record.prev;
    c.your_mesh.restore_halfedge(0, record);
    const Verdict verdict = c.judge();
    CHECK(verdict.reason == "invalid mesh");
    CHECK(contains(verdict.details, "your mesh is invalid"));
    CHECK(contains(verdict.details, "h0"));
  }
  SECTION("different counts") {
    Case c("A1.split.interior");
    c.your_mesh = c.input;  // "returned" but did nothing
    const Verdict verdict = c.judge();
    CHECK(verdict.reason == "mesh differs");
    CHECK(contains(verdict.details, "the reference's has"));
  }
}

TEST_CASE("a refusal must leave the mesh unchanged, bit for bit", "[grader][judge]") {
  Case c("A1.flip.boundary_refused");
  const Vertex v = c.your_mesh.vertex(0);
  v.set_position(v.position());  // same value: no change
  CHECK(c.judge().passed);
  c.your_mesh.restore_vertex(0, c.your_mesh.vertex_halfedge(0),
                             v.position() + glm::dvec3(1e-15, 0, 0));
  const Verdict verdict = c.judge();
  CHECK(verdict.reason == "refused but changed the mesh");
  CHECK(contains(verdict.details, "v0's position changed"));
}

TEST_CASE("a random sequence stops at the first divergent operation", "[grader][judge]") {
  Case c("A1.collapse.random_icosphere");
  std::size_t k = 0;
  while (c.expected.outcomes[k].status != OutcomeStatus::Refused) ++k;
  INFO("seed " << c.test.seed << ", first refusal at #" << k + 1);
  c.yours.outcomes[k] = {OutcomeStatus::Returned,
                         ReturnedElement{ElementKind::Vertex, 0, {{0, 0, 0}}}, ""};
  const Verdict verdict = c.judge();
  CHECK(verdict.reason == "did not refuse");
  CHECK(contains(verdict.details,
                 "operation #" + std::to_string(k + 1) + " (collapse the edge between"));
  CHECK(contains(verdict.details, "expected a refusal (rule "));  // rebuilt up to operation k
}

TEST_CASE("stubs are 'not implemented'; an exception is 'threw'", "[grader][judge][runner]") {
  Case c("A1.collapse.interior", "student");
  REQUIRE(c.yours.outcomes.size() == 1);
  CHECK(c.yours.outcomes[0].status == OutcomeStatus::NotImplemented);
  Verdict verdict = c.judge();
  CHECK(verdict.reason == "not implemented");
  CHECK(contains(verdict.details, "collapse_edge is not implemented yet (handout A1"));
  c.yours.outcomes[0] = {OutcomeStatus::Threw, std::nullopt, "op #1 collapse_edge threw: oops"};
  verdict = c.judge();
  CHECK(verdict.reason == "threw an exception");
  CHECK(contains(verdict.details, "oops"));
}

TEST_CASE("an invariant break is told by the stop reason, never by the message",
          "[grader][judge]") {
  Case c("A1.split.interior");
  // Ops' own wording for a refusal that changed the mesh has no " broke ": the reason counts.
  c.yours.outcomes[0] = {OutcomeStatus::Stopped, std::nullopt,
                         "op #1 split_edge(e3) refused but changed v2",
                         OpsStopped::Reason::InvariantBroken};
  CHECK(c.judge().reason == "broke an invariant");
  // A student's message that looks like a break does not make one.
  c.yours.outcomes[0] = {OutcomeStatus::Stopped, std::nullopt,
                         "op #1 split_edge broke everything (not really)",
                         OpsStopped::Reason::Cancelled};
  CHECK(c.judge().reason == "stopped");
  c.yours.outcomes[0].stop_reason = std::nullopt;  // the runner's own stop: an edge not found
  CHECK(c.judge().reason == "stopped");
}

TEST_CASE("prerequisite independence: Ops on the reference's local operations",
          "[grader][runner]") {
  // A task graded on the student track whose Ops uses the reference's local operations: the
  // stubs are never called, so the result is the reference's.
  TestCase test = find("A1.split.random_disk");
  test.local_ops_track = "reference";
  const Mesh input = make_input(test);
  const Expected expected = compute_expected(test, input);
  Mesh mesh = input;
  const Task task = make_task(test, input, expected.operations, "student");
  CHECK(task.local_ops_track == "reference");
  const LocalOpsResult result = execute_local_ops(task, mesh);
  CHECK(judge_local_ops(test, input, expected, result, mesh).passed);
  Mesh own = input;
  Task own_task = task;
  own_task.local_ops_track = "";
  CHECK(execute_local_ops(own_task, own).outcomes.at(0).status == OutcomeStatus::NotImplemented);
}

TEST_CASE("the runner stops before any call for a part or a payload it does not know",
          "[grader][runner]") {
  const TestCase test = find("A1.flip.interior");
  const Mesh input = make_input(test);
  Task task = make_task(test, input, compute_expected(test, input).operations, "reference");
  Task unknown = task;
  unknown.part = "a9_nothing";
  Mesh mesh = input;
  RunResult result = execute_task(unknown, mesh);
  CHECK(contains(result.stopped, "unknown grader part 'a9_nothing' (known: a1_local_ops, "));
  CHECK(same_raw_records(mesh, input));
  // The judge reads a stopped result as one stopped outcome: "stopped", with the reason.
  const LocalOpsResult read = local_ops_result(result, 1);
  REQUIRE(read.outcomes.size() == 1);
  CHECK(read.outcomes[0].status == OutcomeStatus::Stopped);
  task.payload.erase("operations");
  result = execute_task(task, mesh);
  CHECK(contains(result.stopped, "cannot read the task's operations: missing field 'operations'"));
}

TEST_CASE("the runner stops, naming the position, when an addressed edge is missing",
          "[grader][runner]") {
  const TestCase test = find("A1.flip.interior");
  const Mesh input = make_input(test);
  OperationSpec op = compute_expected(test, input).operations[0];
  op.to += glm::dvec3(5, 5, 5);
  Mesh mesh = input;
  const LocalOpsResult result =
      execute_local_ops(make_task(test, input, {op, op}, "reference"), mesh);
  REQUIRE(result.outcomes.size() == 1);  // stopped after the first
  CHECK(result.outcomes[0].status == OutcomeStatus::Stopped);
  CHECK(contains(result.outcomes[0].message, "your mesh has no vertex at ("));
}

}  // namespace dgp::grader

namespace dgp::grader {

TEST_CASE("handle-choice rounds: a difference in one copy fails, naming that round",
          "[grader][judge][rounds]") {
  Case c("A1.split.interior");
  REQUIRE(c.yours.outcomes.size() >= 4);
  REQUIRE(c.judge().passed);
  // Move the vertex returned in round 3 a little: only that copy differs.
  const Vertex m = c.your_mesh.vertex(c.yours.outcomes[2].element->index);
  m.set_position(m.position() + glm::dvec3(0, 0, 1e-3));
  const Verdict verdict = c.judge();
  CHECK_FALSE(verdict.passed);
  CHECK(verdict.reason == "mesh differs");
  CHECK(contains(verdict.details, "operation #3 (split the edge between"));
  CHECK(contains(verdict.details, "the halfedge of its origin"));
}

TEST_CASE("handle-choice rounds: a refusal that rewrote a handle is caught bit for bit",
          "[grader][judge][rounds]") {
  Case c("A1.flip.boundary_refused");
  REQUIRE(c.judge().passed);
  const Face f = *c.your_mesh.faces().begin();
  f.set_halfedge(f.halfedge().next());
  const Verdict verdict = c.judge();
  CHECK_FALSE(verdict.passed);
  CHECK(verdict.reason == "refused but changed the mesh");
}

}  // namespace dgp::grader
