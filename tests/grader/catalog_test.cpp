// The catalog of graded tests: ids, coverage of every A1 operation (easy, boundary,
// refusal and random cases), points per assignment, visibility, and inputs that build.

#include "grader/catalog.h"

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/part.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/runner_ops.h"
#include "mesh/validate.h"

namespace dgp::grader {

// An A2 test's settings are valid for its scheme (functions.h check_settings).
bool check_nothrow_settings(const TestCase& test) {
  const SubdivisionSpec& spec = subdivision_spec(test);
  check_settings(*spec.scheme, spec.settings);
  return true;
}

TEST_CASE("catalog ids are unique, well formed and name their assignment", "[grader][catalog]") {
  const std::vector<TestCase> tests = catalog();
  REQUIRE(tests.size() >= 30);
  std::set<std::string> ids;
  const std::regex form(R"([A-Z][0-9]+x?\.[a-z_]+\.[a-z0-9_]+)");
  for (const TestCase& test : tests) {
    INFO(test.id);
    CHECK(ids.insert(test.id).second);
    CHECK(std::regex_match(test.id, form));
    CHECK(test.id.rfind(test.assignment + ".", 0) == 0);
    // Points, or none for an informational test that says so in its title.
    CHECK((test.points > 0 || (test.points == 0 && test.title.ends_with("(informational)"))));
    CHECK(test.timeout_seconds > 0);
    CHECK(test.timeout_seconds <= 30);
    CHECK_FALSE(test.title.empty());
    CHECK(bool(test.make_mesh));
    CHECK_NOTHROW(part_grader(test.part));  // every test belongs to a part of the list
    if (is_query_test(test))
      CHECK(bool(query_spec(test).make_queries));
    else if (is_subdivision_test(test))
      CHECK(subdivision_spec(test).scheme->part() == "A2");
    else
      CHECK((local_ops_spec(test).random.count > 0 || bool(local_ops_spec(test).make_operations)));
  }
}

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

TEST_CASE("points per assignment: A1 is 100, its extra credit A1x 15, A6 50, A2 65",
          "[grader][catalog]") {
  const std::vector<AssignmentPoints> totals = points_per_assignment(catalog());
  REQUIRE(totals.size() == 4);
  CHECK(totals[2].assignment == "A6");
  CHECK(totals[2].points == Approx(has_hidden_tests() ? 50 : 40));
  CHECK(totals[3].assignment == "A2");
  CHECK(totals[3].points == Approx(has_hidden_tests() ? 65 : 50));
  CHECK(totals[0].assignment == "A1");
  CHECK_FALSE(totals[0].extra_credit);
  CHECK(totals[1].assignment == "A1x");
  CHECK(totals[1].extra_credit);
  if (has_hidden_tests()) {
    CHECK(totals[0].points == Approx(100));
    CHECK(totals[1].points == Approx(15));
  }
}

TEST_CASE("visibility: mostly visible, some hidden, some after the due date", "[grader][catalog]") {
  std::map<Visibility, int> count;
  for (const TestCase& test : catalog()) ++count[test.visibility];
  CHECK(count[Visibility::Visible] >
        2 * (count[Visibility::Hidden] + count[Visibility::AfterDueDate]));
  if (has_hidden_tests()) {
    CHECK(count[Visibility::Hidden] >= 3);
    CHECK(count[Visibility::AfterDueDate] >= 1);
  } else {
    CHECK(count[Visibility::Hidden] + count[Visibility::AfterDueDate] == 0);
  }
}

TEST_CASE("every test's input is a valid mesh and its fixed operation is addressable",
          "[grader][catalog]") {
  for (const TestCase& test : catalog()) {
    INFO(test.id << " seed " << test.seed);
    const Mesh input = make_input(test);
    CHECK(validate(input).ok());
    if (is_query_test(test))
      CHECK_FALSE(query_spec(test).make_queries(input, test.seed).empty());
    else if (is_subdivision_test(test))
      CHECK(check_nothrow_settings(test));
    else if (local_ops_spec(test).random.count == 0) {
      const std::vector<OperationSpec> ops = local_ops_spec(test).make_operations(input, test.seed);
      CHECK(ops.size() == components(input).size());
      Mesh addressed = input;  // every round's handles and element are found by position
      for (const OperationSpec& op : ops) {
        std::string why;
        const bool found =
            address_operation(addressed, op, locate_tolerance(input), why).has_value();
        INFO(why);
        CHECK(found);
      }
      CHECK(validate(addressed).ok());
    }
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

// The rows of the handout's table of graded tests: "| `id` | points | title |".
std::vector<std::string> handout_rows(const std::string& handout) {
  std::ifstream in(std::string(DGP_SOURCE_DIR) + "/handouts/" + handout);
  REQUIRE(in);
  std::vector<std::string> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<!-- graded-tests", 0) == 0)
      inside = true;
    else if (line.rfind("<!-- end graded-tests", 0) == 0)
      inside = false;
    else if (inside && line.rfind("| `", 0) == 0)
      rows.push_back(line);
  }
  return rows;
}

std::string points_text(double points) {
  std::ostringstream out;
  out << points;
  return out.str();
}

TEST_CASE("the handout's table of graded tests is the catalog's visible A1 tests",
          "[grader][catalog][handout]") {
  std::vector<std::string> expected;
  for (const TestCase& test : catalog()) {
    if ((test.assignment == "A1" || test.assignment == "A1x") &&
        test.visibility == Visibility::Visible)
      expected.push_back("| `" + test.id + "` | " + points_text(test.points) + " | " + test.title +
                         " |");
  }
  REQUIRE(expected.size() >= 30);
  const std::vector<std::string> rows = handout_rows("A1-local-operations.md");
  for (std::size_t k = 0; k < std::max(rows.size(), expected.size()); ++k) {
    INFO("row " << k + 1 << " of the table in handouts/A1-local-operations.md §7");
    CHECK((k < rows.size() ? rows[k] : "(missing)") ==
          (k < expected.size() ? expected[k] : "(none: the catalog has no more)"));
  }
}

TEST_CASE("the A2 handout's table of graded tests is the catalog's visible A2 tests",
          "[grader][catalog][handout]") {
  std::vector<std::string> expected;
  for (const TestCase& test : catalog()) {
    if (test.assignment == "A2" && test.visibility == Visibility::Visible)
      expected.push_back("| `" + test.id + "` | " + points_text(test.points) + " | " + test.title +
                         " |");
  }
  REQUIRE(expected.size() >= 12);
  const std::vector<std::string> rows = handout_rows("A2-subdivision.md");
  for (std::size_t k = 0; k < std::max(rows.size(), expected.size()); ++k) {
    INFO("row " << k + 1 << " of the table in handouts/A2-subdivision.md §7");
    CHECK((k < rows.size() ? rows[k] : "(missing)") ==
          (k < expected.size() ? expected[k] : "(none: the catalog has no more)"));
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

TEST_CASE("glob patterns select tests by id", "[grader][catalog]") {
  CHECK(glob_match("A1.flip.*", "A1.flip.interior"));
  CHECK_FALSE(glob_match("A1.flip.*", "A1.split.interior"));
  CHECK(glob_match("*", ""));
  CHECK(glob_match("A?.*.random_*", "A1.split.random_disk"));
  CHECK_FALSE(glob_match("A1", "A1x"));
  CHECK(glob_match("*a*a*a*a*b", std::string(40, 'a') + "b"));
  CHECK_FALSE(glob_match("*a*a*a*a*b", std::string(40, 'a')));
  for (const TestCase& test : select_tests("A1x.*")) CHECK(test.assignment == "A1x");
  CHECK(select_tests("no.such.*").empty());
}

}  // namespace dgp::grader
