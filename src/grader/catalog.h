#pragma once
// The catalog of graded tests, in one place (DESIGN.md "Grader"). Each test names its
// assignment, points, visibility, timeout, how its input is generated and how it is judged.
// A1's visible tests are defined in catalog_a1.cpp; its hidden and after-due-date tests in
// reference/grading/, compiled only into the instructor's build. Later assignments add
// their tests the same way.
//
// Example: for (const TestCase& test : select_tests("A1.flip.*")) ...

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grader/protocol.h"
#include "grader/results.h"
#include "mesh/mesh.h"

namespace dgp::grader {

// What a test exercises, so the catalog can be checked for coverage.
enum class TestKind { Easy, Boundary, Refusal, Random };
const char* to_string(TestKind kind);  // "easy", "boundary", "refusal", "random"

// Operations drawn at random: at each step a live edge (or face) of the current mesh,
// uniformly, with an operation drawn from `mix` by weight. The judge draws them while
// running the reference, so later operations address elements that exist by then.
struct RandomSequence {
  std::vector<std::pair<OpKind, double>> mix;  // operation, weight
  std::size_t count = 0;                       // 0: the test's operations are fixed
};

struct TestCase {
  std::string id;          // "A1.flip.interior"
  std::string assignment;  // "A1", or "A1x" for A1's extra credit
  std::string title;       // one line: "flip_edge: an interior edge of a triangle grid"
  double points = 1;
  Visibility visibility = Visibility::Visible;
  double timeout_seconds = 10;
  std::uint64_t seed = 1;
  TestKind kind = TestKind::Easy;
  OpKind op = OpKind::Flip;  // the operation graded
  // Prerequisite independence: whose local operations the runner's Ops calls. "" = the
  // graded track's own; "reference" = the reference's, so an algorithm is graded without
  // charging a bug of the student's local operations twice.
  std::string local_ops_track;
  double position_tolerance = 1e-9;  // relative to the bounding-box diagonal
  // The input mesh; reference-free, so the student tree can rebuild it.
  std::function<Mesh(std::uint64_t seed)> make_mesh;
  // Fixed operations chosen on the input (unused when `random.count` > 0).
  std::function<std::vector<OperationSpec>(const Mesh& input, std::uint64_t seed)> make_operations;
  RandomSequence random;
  // A6: the queries asked; when set, the test is a query test (judge_queries) and `op`,
  // `make_operations` and `random` are unused. Reference-free, like make_mesh.
  std::function<std::vector<QueryItem>(const Mesh& input, std::uint64_t seed)> make_queries;
  // A6 speed-up, when > 0: naive over BVH CPU time per query at least this, measured by
  // the judge (timing.h); make_queries gives the naive queries.
  double min_speedup = 0;
  // A1 cost, when > 0: the operations' CPU time at most this many times the reference's,
  // both measured by the judge (timing.h). Needs the reference's runner.
  double cost_factor = 0;
  // A6 rays with exactly representable inputs: a hit on an edge or a corner must be
  // reported (edges are part of the triangle), without the usual near-edge leniency.
  bool exact_edges = false;
};

// Every test of this build: A1's visible tests, the hidden ones when the build has them
// (has_hidden_tests()), then those added with register_test(). \throw InvalidInput on a
// duplicate id [O(tests)].
std::vector<TestCase> catalog();
bool has_hidden_tests();

// Adds a test to catalog() (for the grader's own tests, and later assignments' registrars).
void register_test(TestCase test);

// "*" matches any run of characters, "?" one; anything else matches itself.
bool glob_match(std::string_view pattern, std::string_view text);
// The catalog's tests whose id matches `pattern` ("" = all), in catalog order.
std::vector<TestCase> select_tests(std::string_view pattern);

struct AssignmentPoints {
  std::string assignment;
  double points = 0;
  std::size_t tests = 0;
  bool extra_credit = false;  // assignment ids ending in "x"
};
// Totals per assignment, in catalog order.
std::vector<AssignmentPoints> points_per_assignment(const std::vector<TestCase>& tests);

// Catalog parts, defined one per file (catalog_a1.cpp, reference/grading/a1_hidden.cpp).
void add_a1_tests(std::vector<TestCase>& tests);
void add_a1_hidden_tests(std::vector<TestCase>& tests);
void add_a6_tests(std::vector<TestCase>& tests);         // catalog_a6.cpp
void add_a6_hidden_tests(std::vector<TestCase>& tests);  // reference/grading/a6_hidden.cpp

}  // namespace dgp::grader
