// Part A1 in the catalog: coverage of every operation (easy, boundary, refusal and random
// cases), fixed operations that address their element, the reference's refusals, the
// handout's table, and handle-choice rounds.

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/parts/a1_local_ops_judge.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "handout_table.h"
#include "mesh/validate.h"

namespace dgp::grader {

TEST_CASE("every A1 operation has easy, boundary, refusal and random tests", "[grader][catalog]") {
  std::map<LocalOp, std::set<TestKind>> kinds;
  for (const TestCase& test : catalog()) {
    if (is_local_ops_test(test)) kinds[local_ops_spec(test).op].insert(test.kind);
  }
  using K = TestKind;
  const std::set<K> all = {K::Easy, K::Boundary, K::Refusal, K::Random};
  CHECK(kinds[local_op("flip_edge")] == all);
  CHECK(kinds[local_op("collapse_edge")] == all);
  CHECK(kinds[local_op("triangulate_face")] == all);
  CHECK(kinds[local_op("split_edge")] == all);
  for (LocalOp op :
       {local_op("collapse_face"), local_op("dissolve_edge"), local_op("extrude_face")}) {
    INFO(op->name);
    CHECK(kinds[op].count(K::Easy) == 1);
    CHECK((kinds[op].count(K::Refusal) + kinds[op].count(K::Boundary)) >= 1);
    if (has_hidden_tests() || op == local_op("dissolve_edge"))
      CHECK(kinds[op].count(K::Random) == 1);
  }
}

TEST_CASE("A1 catalog: every fixed operation is addressable, one per component",
          "[grader][catalog]") {
  for (const TestCase& test : catalog()) {
    if (!is_local_ops_test(test)) continue;
    INFO(test.id << " seed " << test.seed);
    CHECK((local_ops_spec(test).random.count > 0 || bool(local_ops_spec(test).make_operations)));
    if (local_ops_spec(test).random.count > 0) continue;
    const Mesh input = make_input(test);
    const std::vector<OperationSpec> ops = local_ops_spec(test).make_operations(input, test.seed);
    CHECK(ops.size() == components(input).size());
    Mesh addressed = input;  // every round's handles and element are found by position
    for (const OperationSpec& op : ops) {
      std::string why;
      const bool found = address_operation(addressed, op, locate_tolerance(input), why).has_value();
      INFO(why);
      CHECK(found);
    }
    CHECK(validate(addressed).ok());
  }
}

TEST_CASE("the reference refuses every round of a refusal case and no round of another",
          "[grader][catalog][contract]") {
  if (!reference_available()) {
    WARN("no reference in this build: the contract's refusals are checked in the instructor tree");
    return;
  }
  for (const TestCase& test : catalog()) {
    if (!is_local_ops_test(test) || local_ops_spec(test).random.count > 0) continue;
    INFO(test.id);
    const Expected expected = compute_expected(test, make_input(test));
    for (const Outcome& outcome : expected.outcomes)
      CHECK(to_string(outcome.status) ==
            std::string(test.kind == TestKind::Refusal ? "refused" : "returned"));
  }
}

// The stored halfedges in force when round `op` of a test calls its operation.
struct RoundState {
  Mesh mesh;
  Halfedge h;
};
RoundState state_of_round(const Mesh& input, const OperationSpec& op) {
  RoundState state{input, {}};
  std::string why;
  const std::optional<Index> h = address_operation(state.mesh, op, locate_tolerance(input), why);
  INFO(why);
  REQUIRE(h);
  state.h = state.mesh.halfedge(*h);
  return state;
}

TEST_CASE("handle-choice rounds: each hand-made case runs once per copy, one copy per round",
          "[grader][catalog][rounds]") {
  for (const TestCase& test : catalog()) {
    if (!is_local_ops_test(test) || local_ops_spec(test).random.count > 0) continue;
    INFO(test.id);
    const Mesh input = make_input(test);
    const std::vector<OperationSpec> ops = local_ops_spec(test).make_operations(input, test.seed);
    CHECK(ops.size() >= 2);
    CHECK(ops.size() % 2 == 0);
    CHECK(components(input).size() == ops.size());
    for (const OperationSpec& op : ops) CHECK_FALSE(op.handles.empty());
  }
}

TEST_CASE(
    "handle-choice rounds: the operated edge runs both ways and each endpoint stores "
    "each halfedge that touches it",
    "[grader][catalog][rounds]") {
  for (const char* id :
       {"A1.flip.interior", "A1.split.interior", "A1.collapse.interior", "A1x.dissolve.interior"}) {
    INFO(id);
    const TestCase test = select_tests(id).at(0);
    const Mesh input = make_input(test);
    std::set<std::string> seen;
    for (const OperationSpec& op : local_ops_spec(test).make_operations(input, test.seed)) {
      const RoundState round = state_of_round(input, op);
      const Halfedge h = round.h, t = h.twin();
      const Edge e = h.edge();
      seen.insert(e.halfedge() == h ? "edge along h" : "edge along t");
      if (h.vertex().halfedge() == h) seen.insert("a stores h");
      if (t.vertex().halfedge() == t) seen.insert("b stores t");
      if (h.vertex().halfedge() == t.next()) seen.insert("a stores t.next()");
      if (t.vertex().halfedge() == h.next()) seen.insert("b stores h.next()");
      if (h.face().halfedge() == h) seen.insert("f stores h");
      if (h.face().halfedge() == h.next()) seen.insert("f stores h.next()");
      if (t.face().halfedge() == t) seen.insert("g stores t");
      if (h.next().tip().halfedge() == h.prev()) seen.insert("c stores h.prev()");
    }
    CHECK(seen == std::set<std::string>{"edge along h", "edge along t", "a stores h", "b stores t",
                                        "a stores t.next()", "b stores h.next()", "f stores h",
                                        "f stores h.next()", "g stores t", "c stores h.prev()"});
  }
}

TEST_CASE("handle-choice rounds: a face operation's neighbours and corners rotate too",
          "[grader][catalog][rounds]") {
  const TestCase test = select_tests("A1.triangulate.quad").at(0);
  const Mesh input = make_input(test);
  std::set<std::string> seen;
  for (const OperationSpec& op : local_ops_spec(test).make_operations(input, test.seed)) {
    const RoundState round = state_of_round(input, op);
    CHECK(round.h.face().halfedge() == round.h);  // the fan corner is the test's
    const Halfedge across = round.h.twin();
    seen.insert(across.edge().halfedge() == round.h ? "edge along h" : "edge along twin");
    if (across.face().halfedge() == across) seen.insert("neighbour stores the twin");
    if (round.h.vertex().halfedge() == round.h) seen.insert("corner stores h");
  }
  CHECK(seen == std::set<std::string>{"edge along h", "edge along twin",
                                      "neighbour stores the twin", "corner stores h"});
}

TEST_CASE("points: A1 is 100, its extra credit A1x 15", "[grader][catalog]") {
  if (!has_hidden_tests()) return;  // the student release holds the visible share only
  CHECK(assignment_points("A1") == Approx(100));
  CHECK(assignment_points("A1x") == Approx(15));
}

}  // namespace dgp::grader
