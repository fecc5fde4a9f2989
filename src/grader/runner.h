#pragma once
// The untrusted runner's logic (DESIGN.md "Grader"): it reads one test's task, runs the
// track's functions on the input, and reports what happened. It holds no expected output
// and no verdict: the judge (grade.h) decides. The judge also calls execute_task() with
// the reference track to compute expected results, so both sides run the same driver.

#include <filesystem>

#include "grader/protocol.h"
#include "mesh/mesh.h"

namespace dgp::grader {

// Runs the task on `mesh` with its part's runner (part.h), the graded track task.track and
// the local operations of task.local_ops_track (or task.track); result.stopped says why
// nothing ran when a track or the part is not in this runner, or when the graded track
// holds only its local operations (Track::local_operations_only). Never throws for what the
// track's functions do [O(the part's run)].
RunResult execute_task(const Task& task, Mesh& mesh);

// Reads FOLDER/task.json and its input mesh and runs execute_task. With result_fd >= 0
// (under the grader) it writes the result bundle (protocol.h) there and nothing else;
// otherwise the raw dump and then FOLDER/result.json (last, so a crash leaves no result).
// Returns 0 when the result was written, 2 when the task or its input could not be read
// or the result could not be written.
int run_task_folder(const std::filesystem::path& folder, int result_fd = -1);

// `dgp-runner TASK_FOLDER [--result-fd N]`: run_task_folder, with usage errors on stderr
// (exit 2).
int runner_main(int argc, char** argv);

}  // namespace dgp::grader
