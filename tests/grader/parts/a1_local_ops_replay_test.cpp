// dgp replay's failing step (grader/parts/a1_local_ops_replay.h): the first outcome that differs,
// else the first operation after which the mesh differs from the reference's.

#include "grader/parts/a1_local_ops_replay.h"

#include <catch2/catch.hpp>

#include "grader/runner.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

TestCase find(const std::string& id) {
  for (TestCase& test : catalog())
    if (test.id == id) return std::move(test);
  FAIL("no test " << id);
  return {};
}

// Eight original edges of an icosphere(1), split in turn, and the reference's results.
struct Splits {
  TestCase test = find("A1.split.interior");
  Mesh input = icosphere(1);
  Task task;
  Expected expected;
  LocalOpsResult result;
  Splits() {
    task.test = test.id;
    task.part = test.part;
    task.track = "reference";
    LocalOpsTask payload;
    payload.locate_tolerance = locate_tolerance(input);
    for (Index e : {0, 10, 20, 30, 40, 50, 60, 70}) {
      const Halfedge h = input.edge(e).halfedge();
      payload.operations.push_back(
          {local_op("split_edge"), h.vertex().position(), h.tip().position(), {}, {}});
    }
    set_local_ops_task(task, payload);
    expected.operations = payload.operations;
    expected.mesh = input;
    expected.outcomes = execute_local_ops(task, expected.mesh).outcomes;
    result.outcomes = expected.outcomes;
  }
};

}  // namespace

TEST_CASE("replay step: the first differing outcome, else the first differing mesh",
          "[grader][replay]") {
  Splits s;
  REQUIRE(s.result.outcomes.size() == 8);
  SECTION("every outcome agrees: a binary search finds the first differing mesh") {
    for (std::size_t wrong = 0; wrong < 8; ++wrong) {
      int calls = 0;
      const auto differs = [&](std::size_t k) { return ++calls, k >= wrong; };
      CHECK(failing_operation(s.expected, s.result, differs) == wrong);
      CHECK(calls <= 3);  // log2(8)
    }
  }
  SECTION("an outcome that differs comes first, without comparing meshes") {
    s.result.outcomes[2] = {OutcomeStatus::Refused, std::nullopt, ""};
    CHECK(failing_operation(s.expected, s.result, [](std::size_t) -> bool {
            FAIL();
            return true;
          }) == 2);
  }
  SECTION("an operation that stopped is where it went wrong") {
    s.result.outcomes.resize(4);
    s.result.outcomes[3] = {OutcomeStatus::Stopped, std::nullopt, "op #4 split_edge broke ..."};
    CHECK(failing_operation(s.test, s.task, s.input, s.expected, s.result) == 3);
  }
  SECTION("the reference's own run leaves the reference's mesh after every operation") {
    for (std::size_t k = 0; k < 8; k += 3)
      CHECK_FALSE(meshes_differ_after(s.test, s.task, s.input, k));
  }
}

}  // namespace dgp::grader
