#pragma once
// An assignment part of the grader (A1 local operations, A6 queries, ...): the unit a new
// assignment adds. A part has two sides, on either side of the sandbox:
//   PartRunner (runner, untrusted process): what its task's payload asks and how it is run;
//   PartGrader (judge, trusted): the task it writes for one of its tests, and the verdict.
// A task and a result carry the part's own payload (Task::payload, RunResult::payload,
// members of task.json / result.json beside the framework's); only the part reads it, and
// it reads a result as hostile input.
//
// A new part P needs (nothing else in src/grader, src/cli or the shared tests):
//   src/grader/parts/P.h             its TestCase spec, task and result payloads
//   src/grader/parts/P_run.cpp       the PartRunner `P_runner()` (runner side; with
//                                    P_run*.cpp and P_protocol*.cpp, if any)
//   src/grader/parts/P.cpp           the PartGrader `P_grader()`: grade(), expected() and
//                                    replay() (judge side; with any other P_*.cpp)
//   src/grader/parts/P_catalog.cpp   `add_P_tests()`, its visible tests
//   reference/grading/P_hidden.cpp   `add_P_hidden_tests()`, its hidden tests (a missing
//                                    file stops configuration unless reference/ is absent)
//   one entry X(P) in DGP_GRADER_PARTS (parts/parts.h).
// Its tests are tests/grader/parts/P_test.cpp and P_*_test.cpp (the target grader_P_test)
// and, for its CLI tests, tests/grader/parts/P.cmake.
// CMake finds the files by name (core.cmake).

#include <cstddef>
#include <exception>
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
struct Expected;  // expected.h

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

// Writes `task` into context.folder and runs it through context.receive (room for `items`
// items); a verdict when there is nothing to judge.
std::optional<Verdict> send_task(const Task& task, const PartContext& context, std::size_t items,
                                 ResultBundle& bundle, double* cpu_seconds = nullptr);
// The verdict for a result or raw dump that cannot be read (`error`, an IOError).
Verdict garbled_result(const std::exception& error);
// The expected results `grade` judges `test` against: read from context.expected_dir, or
// computed with the reference (expected.h).
Expected expected_for(const TestCase& test, const Mesh& input, const PartContext& context);

// What `dgp replay` gives a part for one test.
struct ReplayContext {
  std::filesystem::path dir;  // holds ID.input.obj; the part writes task.json and meshes here
  std::string input_path;     // dir/ID.input.obj, as printed
  std::string track;          // whose functions run, in this process
  bool expected_from_files = false;
  std::filesystem::path expected_dir;
  bool viewer_available = false;  // this build has dgp-view
  bool view = false;              // --view: the caller opens `view_path` after the replay
};
struct ReplayVerdict {
  bool passed = false;
  std::string view_path;  // what --view opens
};
// "ID: title\nseed S\ninput: PATH\n", the opening lines of every replay.
void print_replay_heading(const TestCase& test, const std::string& input_path);
// "passed", or "FAILED: reason" and the details (terminal-safe); returns verdict.passed.
bool print_replay_verdict(const Verdict& verdict);

// The judge's side of a part.
class PartGrader {
 public:
  virtual ~PartGrader() = default;
  virtual std::string_view name() const = 0;  // the part's key, as PartRunner::part
  // Writes the test's task, runs it through context.receive and judges what came back
  // [O(the test)]. \throw Error only when grading itself cannot run.
  virtual Verdict grade(const TestCase& test, const Mesh& input,
                        const PartContext& context) const = 0;
  // The reference's expected results for `test` (expected.h compute_expected; also what
  // `dgp grade --regenerate-expected` stores). The default holds nothing: a part judged
  // without stored results keeps only the input's fingerprint in its file.
  // \throw Error when the reference is needed and not linked, or fails.
  virtual Expected expected(const TestCase& test, const Mesh& input) const;
  // `dgp replay` of `test` in this process: writes the task and the meshes into
  // context.dir, runs context.track's functions, prints what happened and the judge's
  // verdict [O(the test)]. \throw Error when it cannot run (no expected results, ...).
  virtual ReplayVerdict replay(const TestCase& test, const Mesh& input,
                               const ReplayContext& context) const = 0;
};

// Every part, in DGP_GRADER_PARTS order (judge side / runner side).
std::span<const PartGrader* const> part_graders();
std::span<const PartRunner> part_runners();
// \throw InvalidInput naming the known parts.
const PartGrader& part_grader(std::string_view name);
const PartRunner& part_runner(std::string_view name);

}  // namespace dgp::grader
