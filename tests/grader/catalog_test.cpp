// The catalog of graded tests, whatever their part: ids, points per assignment,
// visibility, and inputs that build. Each part's own checks are in parts/P_test.cpp.

#include "grader/catalog.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "grader/expected.h"
#include "grader/part.h"
#include "mesh/validate.h"

namespace dgp::grader {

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
  }
}

TEST_CASE("points per assignment: one total per assignment, in catalog order",
          "[grader][catalog]") {
  const std::vector<TestCase> tests = catalog();
  const std::vector<AssignmentPoints> totals = points_per_assignment(tests);
  std::vector<std::string> order;  // assignments as the catalog first names them
  for (const TestCase& test : tests)
    if (std::find(order.begin(), order.end(), test.assignment) == order.end())
      order.push_back(test.assignment);
  REQUIRE(totals.size() == order.size());
  for (std::size_t k = 0; k < totals.size(); ++k) {
    CHECK(totals[k].assignment == order[k]);
    CHECK(totals[k].points > 0);
    CHECK(totals[k].extra_credit == (totals[k].assignment.back() == 'x'));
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

TEST_CASE("every test's input is a valid mesh", "[grader][catalog]") {
  for (const TestCase& test : catalog()) {
    INFO(test.id << " seed " << test.seed);
    CHECK(validate(make_input(test)).ok());
  }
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
