#pragma once
// The catalog of graded tests, in one place (DESIGN.md "Grader"). Each test names its
// assignment, points, visibility, timeout, how its input is generated and how it is judged.
// Each part (part.h) defines its visible tests in parts/P_catalog.cpp, its hidden and
// after-due-date tests in reference/grading/P_hidden.cpp, compiled only into the
// instructor's build.
//
// Example: for (const TestCase& test : select_tests("A1.flip.*")) ...

#include <any>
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

struct TestCase {
  std::string id;          // "A1.flip.interior"
  std::string assignment;  // "A1", or "A1x" for A1's extra credit
  std::string title;       // one line: "flip_edge: an interior edge of a triangle grid"
  double points = 1;
  Visibility visibility = Visibility::Visible;
  double timeout_seconds = 10;
  std::uint64_t seed = 1;
  TestKind kind = TestKind::Easy;
  // Prerequisite independence: whose local operations the runner's Ops calls. "" = the
  // graded track's own; "reference" = the reference's, so an algorithm is graded without
  // charging a bug of the student's local operations twice.
  std::string local_ops_track;
  double position_tolerance = 1e-9;  // relative to the bounding-box diagonal
  // The input mesh; reference-free, so the student tree can rebuild it.
  std::function<Mesh(std::uint64_t seed)> make_mesh;
  // The part that runs and judges it (part.h), and what that part needs: its own type
  // (A1: LocalOpsSpec, A6: QuerySpec), read through the part's accessor.
  std::string part;
  std::any spec;
};

// Every test of this build: each part's visible tests then its hidden ones when the build
// has them (has_hidden_tests()), part by part, then those added with register_test().
// \throw InvalidInput on a duplicate id [O(tests)].
std::vector<TestCase> catalog();
bool has_hidden_tests();
// Whether `assignment` ("A1", or "A1x" for its extra credit) is one of `released` ("A1,A6";
// "" is every one). A student release of some parts builds its catalog with its list, so
// that the others' tests are neither listed nor graded there.
bool is_released(std::string_view assignment, std::string_view released);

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

}  // namespace dgp::grader
