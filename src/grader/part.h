#pragma once
// An assignment part of the grader (A1 local operations, A6 queries, ...): the unit a new
// assignment adds. A part has two sides, on either side of the sandbox:
//   PartRunner (runner, untrusted process): what its task's payload asks and how it is run;
//   PartGrader (judge, trusted): the task it writes for one of its tests, and the verdict.
// A task and a result carry the part's own payload (Task::payload, RunResult::payload,
// members of task.json / result.json beside the framework's); only the part reads it, and
// it reads a result as hostile input.
//
// A new part P needs (nothing else in src/grader):
//   src/grader/parts/P.h             its TestCase spec, task and result payloads
//   src/grader/parts/P_run.cpp       the PartRunner `P_runner()` (runner side; with
//                                    P_protocol.cpp, if any, for the payloads' JSON)
//   src/grader/parts/P.cpp           the PartGrader `P_grader()` (judge side)
//   src/grader/parts/P_catalog.cpp   `add_P_tests()`, its visible tests
//   reference/grading/P_hidden.cpp   `add_P_hidden_tests()`, its hidden tests (a missing
//                                    file stops configuration unless reference/ is absent)
//   one entry X(P) in DGP_GRADER_PARTS (parts/parts.h).
// CMake finds the files by name (core.cmake).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/track.h"
#include "grader/protocol.h"

namespace dgp::grader {

struct TestCase;
struct Verdict;

// The runner's side of a part: runs `task`'s payload on `mesh` with the graded track's
// functions and an Ops on `local_ops` (the local operations' track), and fills
// result.payload. Never throws for what the track's functions do; a payload it cannot read
// becomes a stopped result.
struct PartRunner {
  std::string_view part;  // Task::part, "a1_local_ops"
  void (*run)(const Task& task, const Track& graded, const Track& local_ops, Mesh& mesh,
              RunResult& result);
};

// What grade() gives a part for one test.
struct PartContext {
  std::filesystem::path folder;  // holds input.obj; the part writes task.json here
  std::filesystem::path runner;  // the graded runner
  std::string track;             // the graded track's name
  bool expected_from_files = false;
  std::filesystem::path expected_dir;
  // Launches the runner on folder/task.json and decodes its bundle (protocol.h) with room
  // for `items` items; a verdict when there is nothing to judge (it crashed, timed out, or
  // sent a result that is too large or garbled). `cpu_seconds` gets the CPU time it used.
  std::function<std::optional<Verdict>(std::size_t items, ResultBundle& bundle,
                                       double* cpu_seconds)>
      receive;
};

// The judge's side of a part.
class PartGrader {
 public:
  virtual ~PartGrader() = default;
  virtual std::string_view name() const = 0;  // the part's key, as PartRunner::part
  // Writes the test's task, runs it through context.receive and judges what came back
  // [O(the test)]. \throw Error only when grading itself cannot run.
  virtual Verdict grade(const TestCase& test, const Mesh& input,
                        const PartContext& context) const = 0;
};

// Every part, in DGP_GRADER_PARTS order (judge side / runner side).
std::span<const PartGrader* const> part_graders();
std::span<const PartRunner> part_runners();
// \throw InvalidInput naming the known parts.
const PartGrader& part_grader(std::string_view name);
const PartRunner& part_runner(std::string_view name);

}  // namespace dgp::grader
