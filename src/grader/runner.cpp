#include "grader/runner.h"

#include <exception>
#include <iostream>

#include "grader/raw_dump.h"
#include "grader/runner_ops.h"
#include "mesh/io.h"

namespace dgp::grader {

RunResult execute_task(const Task& task, Mesh& mesh) {
  RunResult result;
  result.mesh = task.mesh;
  const Track* local = nullptr;
  try {
    local = &track_named(task.local_ops_track.empty() ? task.track : task.local_ops_track);
    track_named(task.track);  // the graded side must be linked too
  } catch (const std::exception& error) {
    result.outcomes.push_back({OutcomeStatus::Stopped, std::nullopt, error.what()});
    return result;
  }
  if (!task.queries.empty()) {
    run_queries(task, track_named(task.track), mesh, result);
    return result;
  }
  OpsOptions options;
  options.track = local;
  options.checked = task.checked;
  Ops ops(mesh, options);
  for (std::size_t k = 0; k < task.operations.size(); ++k) {
    result.outcomes.push_back(run_operation(ops, *local, mesh, task.operations[k], task, k + 1));
    const OutcomeStatus status = result.outcomes.back().status;
    if (status != OutcomeStatus::Returned && status != OutcomeStatus::Refused) break;
  }
  return result;
}

int run_task_folder(const std::filesystem::path& folder) {
  Task task;
  Mesh mesh;
  try {
    task = read_task(folder / "task.json");
    BuildOptions options;
    options.isolated = IsolatedVertices::Keep;
    mesh = read_mesh((folder / task.input).string(), options).mesh;
  } catch (const std::exception& error) {
    std::cerr << "dgp-runner: " << error.what() << '\n';
    return 2;
  }
  const RunResult result = execute_task(task, mesh);
  try {
    write_raw_dump(mesh, folder / task.mesh);
    write_result(result, folder / "result.json");
  } catch (const std::exception& error) {
    std::cerr << "dgp-runner: " << error.what() << '\n';
    return 2;
  }
  return 0;
}

int runner_main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dgp-runner TASK_FOLDER (reads task.json, writes result.json)\n";
    return 2;
  }
  return run_task_folder(argv[1]);
}

}  // namespace dgp::grader
