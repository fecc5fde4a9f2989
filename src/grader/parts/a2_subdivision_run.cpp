// Part A2's runner side: the task's scheme, from the graded track, on an Ops whose local
// operations come from the local operations' track. Everything the student's code does
// becomes the result's outcome; the judge decides what is right.

#include <exception>

#include "grader/part.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/parts/parts.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

void run(const Task& task, const Track& graded, const Track& local_ops, Mesh& mesh,
         RunResult& result) {
  SubdivisionTask payload;
  try {
    payload = subdivision_task(task);
  } catch (const std::exception& error) {
    result.stopped = std::string("cannot read the task's scheme: ") + error.what();
    return;
  }
  set_subdivision_result(result, run_subdivision(task, payload, graded, local_ops, mesh));
}

}  // namespace

SubdivisionResult run_subdivision(const Task& task, const SubdivisionTask& payload,
                                  const Track& graded, const Track& local_ops, Mesh& mesh) {
  SubdivisionResult result;
  try {
    const FunctionInfo& scheme = assignment_function(payload.function);
    if (scheme.kind != FunctionKind::Algorithm || scheme.part() != "A2")
      throw InvalidInput(payload.function + " is not an A2 scheme");
    check_settings(scheme, payload.settings);
    OpsOptions options;
    options.track = &local_ops;
    options.checked = task.checked;
    options.direct_writes = DirectWrites::PositionsOnly;  // handout A2 §1
    Ops ops(mesh, options);
    try {
      scheme.run(graded, ops, payload.settings);
      ops.finish();  // e.g. a mesh assigned over ops.mesh() after the last step
    } catch (const NotImplemented& error) {
      result.status = OutcomeStatus::NotImplemented, result.message = error.what();
    } catch (const OpsStopped& error) {
      result.status = OutcomeStatus::Stopped, result.stop_reason = error.reason();
      result.message = error.what();
      if (error.reason() == OpsStopped::Reason::OutsideOps)
        result.message = payload.function + " " + result.message + " (handout A2 §1)";
    } catch (const InvalidInput& error) {
      result.status = OutcomeStatus::Threw, result.invalid_input = true;
      result.message = error.what();
    } catch (const std::exception& error) {
      result.status = OutcomeStatus::Threw, result.message = error.what();
    }
  } catch (const std::exception& error) {  // the task itself is wrong, not the scheme
    result.status = OutcomeStatus::Stopped;
    result.message = std::string("cannot run the task's scheme: ") + error.what();
  }
  return result;
}

PartRunner a2_subdivision_runner() { return {kSubdivisionPart, run}; }

}  // namespace dgp::grader
