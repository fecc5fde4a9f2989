// Part A1's runner side: the task's operations, in order, through Ops.

#include <exception>

#include "grader/part.h"
#include "grader/parts/a1_local_ops.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "grader/parts/parts.h"
#include "grader/runner.h"

namespace dgp::grader {
namespace {

void run(const Task& task, const Track&, const Track& local_ops, Mesh& mesh, RunResult& result) {
  LocalOpsTask payload;
  try {
    payload = local_ops_task(task);
  } catch (const std::exception& error) {
    result.stopped = std::string("cannot read the task's operations: ") + error.what();
    return;
  }
  set_local_ops_result(result, run_local_ops(task, payload, local_ops, mesh));
}

}  // namespace

LocalOpsResult run_local_ops(const Task& task, const LocalOpsTask& payload, const Track& local_ops,
                             Mesh& mesh) {
  LocalOpsResult result;
  OpsOptions options;
  options.track = &local_ops;
  options.checked = task.checked;
  Ops ops(mesh, options);
  for (std::size_t k = 0; k < payload.operations.size(); ++k) {
    result.outcomes.push_back(
        run_operation(ops, mesh, payload.operations[k], payload.locate_tolerance, k + 1));
    const OutcomeStatus status = result.outcomes.back().status;
    if (status != OutcomeStatus::Returned && status != OutcomeStatus::Refused) break;
  }
  return result;
}

LocalOpsResult execute_local_ops(const Task& task, Mesh& mesh) {
  const RunResult result = execute_task(task, mesh);
  return local_ops_result(result, local_ops_task(task).operations.size(), "the local run");
}

Task first_operations(Task task, std::size_t count) {
  LocalOpsTask payload = local_ops_task(task);
  if (payload.operations.size() > count) payload.operations.resize(count);
  set_local_ops_task(task, payload);
  return task;
}

PartRunner a1_local_ops_runner() { return {kLocalOpsPart, run}; }

}  // namespace dgp::grader
