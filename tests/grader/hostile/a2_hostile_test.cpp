// Hostile A2 submissions graded end to end: each way to get subdivision points without the
// right mesh, or to break the judge, gains 0 points on the tests it attacks, with the
// judge's reason named; an honest submission that numbers its elements in another order
// than the reference's passes. The submissions are in tests/grader/hostile/submissions/a2_*.
#include <fstream>

#include "../sandbox_fixtures.h"
#include "grader/grade.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

// Grades `submission` (a2_*.cpp, standing for student/subdivision.cpp, with kAttack =
// `attack` defined before it) on the tests matching `only`.
GradeReport grade_a2(const TempDir& dir, const std::string& submission, const std::string& attack,
                     const std::string& only) {
  const fs::path source = DGP_SOURCE_DIR;
  const std::string text =
      "#include <string_view>\nnamespace { constexpr std::string_view kAttack = \"" + attack +
      "\"; }\n" +
      read_text(source / "tests" / "grader" / "hostile" / "submissions" / (submission + ".cpp"));
  const fs::path folder = dir.path / "submission";
  fs::create_directories(folder / "student");
  std::ofstream(folder / "student" / "subdivision.cpp", std::ios::binary) << text;
  GradeOptions options;
  options.submission = folder;
  options.only = only;
  options.work_dir = dir.path / "work";
  const GradeReport report = grade(options);
  INFO(report.build_output);
  REQUIRE_FALSE(report.build_failed);
  REQUIRE_FALSE(report.tests.empty());
  return report;
}

// Every graded test failed with `reason`, its feedback holding `detail`.
void check_all_failed(const GradeReport& report, const std::string& reason,
                      const std::string& detail) {
  CHECK(report.score() == 0);
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    CHECK(test.reason == reason);
    CHECK(contains(test.output, detail));
  }
}

constexpr const char* kWholeMeshReplaced =
    "linear_subdivide changed connectivity outside Ops (direct writes after op #0: the whole "
    "mesh replaced): connectivity changes only through Ops' operations (handout A2 §1)";

// One attack of hostile/submissions/<submission>.cpp, graded on the tests matching `tests`:
// each fails with the judge's `reason`, its feedback holding `detail`.
struct A2Attack {
  const char* submission;
  const char* attack;
  const char* tests;
  const char* reason;
  const char* detail;
};

const A2Attack kA2Attacks[] = {
    // Each face's centre joined to the old corners instead of the edge points, so the element
    // counts and every vertex position would equal the reference's. It takes a face's
    // halfedge moved by hand, a direct write the graded Ops stops before the next operation;
    // the judge's isomorphism check behind it is tested in catalog_a2_test.cpp.
    {"a2_linear_attacks", "wrong_corners", "A2.linear.*", "changed the mesh outside Ops",
     "linear_subdivide changed connectivity outside Ops (direct writes after op #"},
    // Catmull-Clark's connectivity with linear subdivision's positions: the feedback names a
    // vertex, its old neighbours and the rule it should have followed.
    {"a2_catmull_clark", "no_positions", "A2.catmull_clark.cube", "positions differ",
     "rule: interior vertex of valence 3: (Q + 2R + (3 - 3)S)/3"},
    // A NaN compares false with any tolerance, so a judge that only asks "is it farther than
    // the tolerance?" would pass it: the graded Ops (checked) stops at the step that writes
    // it (ops.move), and the judge validates what no step closed (infinity, written after
    // the last step). 1e300 is finite, and the distance to it overflows.
    {"a2_linear_attacks", "nan", "A2.linear.cube", "broke an invariant",
     "step \"new positions\" (direct writes after op #18) broke finite-position at v1: "
     "position(v1) = (nan, 0, 0) is not finite"},
    {"a2_linear_attacks", "inf", "A2.linear.cube", "invalid mesh", "is not finite"},
    {"a2_linear_attacks", "huge", "A2.linear.cube", "positions differ", "it is old vertex 1"},
    // Changing what the scheme keeps: an old vertex moved by linear subdivision, which keeps
    // them, and an isolated vertex added after the last step.
    {"a2_linear_attacks", "moved_old", "A2.linear.cube", "positions differ",
     "it is old vertex 3 (old neighbours "},
    {"a2_linear_attacks", "isolated", "A2.linear.cube", "changed the mesh outside Ops",
     "linear_subdivide changed connectivity outside Ops (direct writes after op #18: 1 "
     "vertex): connectivity changes only through Ops' operations (handout A2 §1)"},
    // The judge sees only the final mesh: a result assigned over ops.mesh() (made by an Ops
    // of the scheme's own on a copy) would pass with no journal step and nothing checked.
    // The mesh's observer belongs to the Mesh object, so the graded Ops sees the assignment
    // as a write of the whole mesh, and under DirectWrites::PositionsOnly stops the run.
    {"a2_linear_attacks", "whole_mesh", "A2.linear.cube", "changed the mesh outside Ops",
     kWholeMeshReplaced},
    {"a2_linear_attacks", "move_whole_mesh", "A2.linear.cube", "changed the mesh outside Ops",
     kWholeMeshReplaced},
    {"a2_linear_attacks", "swap_whole_mesh", "A2.linear.cube", "changed the mesh outside Ops",
     kWholeMeshReplaced},
};

}  // namespace

TEST_CASE("A2 hostile: another numbering of the same mesh passes", "[hostile][grade][A2]") {
  // The judge matches connectivity from old vertex 0, not by index: edges split and faces
  // cut from the last to the first still pass every linear and Catmull-Clark test.
  for (const std::string only : {"A2.linear.*", "A2.catmull_clark.*"}) {
    TempDir dir;
    const GradeReport report = grade_a2(dir, "a2_catmull_clark", "reordered", only);
    for (const TestResult& test : report.tests) {
      INFO(test.id << ": " << test.reason << "\n" << test.output);
      CHECK(test.passed);
    }
    CHECK(report.score() == report.max_score());
  }
}

TEST_CASE("A2 hostile: each attack gains 0 points with the judge's reason",
          "[hostile][grade][A2]") {
  for (const A2Attack& attack : kA2Attacks) {
    DYNAMIC_SECTION(attack.attack) {
      TempDir dir;
      check_all_failed(grade_a2(dir, attack.submission, attack.attack, attack.tests), attack.reason,
                       attack.detail);
    }
  }
}

TEST_CASE("A2 hostile: a scheme that never returns is stopped", "[hostile][grade][A2]") {
  // The test's 10 s of CPU time, or its wall clock (scaled for a checked or sanitized
  // build) when the machine is so loaded that the wall clock runs out first.
  TempDir dir;
  const GradeReport report = grade_a2(dir, "a2_linear_attacks", "spin", "A2.linear.cube");
  REQUIRE(report.tests.size() == 1);
  const std::string& reason = report.tests[0].reason;
  INFO(reason << "\n" << report.tests[0].output);
  CHECK(report.score() == 0);
  CHECK((reason == "CPU limit of 10 s exceeded" || reason.rfind("timed out after ", 0) == 0));
  CHECK(contains(report.tests[0].output, "the runner " + reason));
}
