#pragma once
// Shared by A6's grader tests: a catalog test by id, and the reference's answers to its
// queries, as its runner reports them, with the judge's verdict on them.

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/grade.h"
#include "grader/parts/a6_queries_judge.h"
#include "grader/runner.h"

namespace dgp::grader::a6_testing {

inline TestCase test_named(const std::string& id) {
  const std::vector<TestCase> tests = select_tests(id);
  REQUIRE(tests.size() == 1);
  return tests.front();
}

// The reference's answers to `test`'s queries, as its runner would report them.
struct Answered {
  TestCase test;
  Mesh input;
  std::vector<QueryItem> items;
  QueriesResult result;
};

inline Answered answered(const std::string& id) {
  Answered a{test_named(id), {}, {}, {}};
  a.input = make_input(a.test);
  a.items = query_spec(a.test).make_queries(a.input, a.test.seed);
  Task task = make_task(a.test, "reference");
  set_queries_task(task, {a.items});
  Mesh mesh = a.input;
  a.result = queries_result(execute_task(task, mesh), a.items.size());
  REQUIRE(a.result.answers.size() == a.items.size());
  return a;
}

inline Verdict judged(const Answered& a) {
  return judge_queries(a.test, a.input, a.items, a.result);
}

}  // namespace dgp::grader::a6_testing
