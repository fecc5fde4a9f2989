// The registrar of the reference's local operations (src/assignment/CMakeLists.txt
// dgp_reference_local_ops), in a program linked like dgp-runner-reference-ops: its
// "reference" track holds the local operations and nothing else, and a program with it
// can lend them but neither grade that track nor run its missing algorithms.
#include <catch2/catch.hpp>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "assignment/track.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/runner.h"
#include "mesh/primitives.h"

namespace dgp {
namespace {

#define DGP_CHECK_MEMBER(Type, function, kind, ...)              \
  {                                                              \
    INFO(#function);                                             \
    CHECK((reference.function != nullptr) ==                     \
          (FunctionKind::kind == FunctionKind::LocalOperation)); \
    CHECK(student.function != nullptr);                          \
  }

TEST_CASE("the reference-ops registrar sets the reference's local operations only",
          "[grader][reference_ops]") {
  const Track& reference = track_named("reference");
  const Track& student = track_named("student");
  CHECK(reference.local_operations_only);
  CHECK_FALSE(student.local_operations_only);
  DGP_ASSIGNMENT_FUNCTIONS(DGP_CHECK_MEMBER)
  CHECK(reference.split_edge == &dgp::reference::split_edge);
}

TEST_CASE("a track of local operations only lends them and cannot run an algorithm",
          "[grader][reference_ops]") {
  Mesh mesh = icosphere(0);
  OpsOptions options;
  options.track = &track_named("reference");
  Ops ops(mesh, options);
  CHECK(ops.split(mesh.edge(0)).has_value());  // the reference's split runs
  try {
    assignment_function("loop_subdivide").run(reference_track(), ops, {});
    FAIL("an algorithm missing from the track ran");
  } catch (const Error& error) {
    CHECK(std::string(error.what()) ==
          "track reference has no loop_subdivide (this program links only its local "
          "operations)");
  }
}

TEST_CASE("the runner refuses to grade a track of local operations only",
          "[grader][reference_ops]") {
  grader::Task task;
  task.part = grader::kSubdivisionPart;
  task.track = "reference";
  grader::set_subdivision_task(task, {"loop_subdivide", {}});
  Mesh mesh = icosphere(0);
  const std::size_t vertices = mesh.n_vertices();
  const grader::RunResult result = grader::execute_task(task, mesh);
  CHECK(result.stopped.find("track 'reference' holds only its local operations") !=
        std::string::npos);
  CHECK(mesh.n_vertices() == vertices);
  task.track = "student";  // the student's stub on the reference's local operations runs
  task.local_ops_track = "reference";
  CHECK(grader::execute_task(task, mesh).stopped.empty());
}

}  // namespace
}  // namespace dgp
