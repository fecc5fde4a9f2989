// dgp replay TEST-ID [-o DIR] [--track T] [--view]: reproduces one graded test. Writes its
// input mesh (and the task, the expected mesh and, when valid, yours) into DIR, runs the
// track's function on it in this process under checked Ops, and prints the judge's verdict
// with the first mismatch. A failed test also gets the mesh just before the failing
// operation and a scene that replays the test's operations in dgp-view up to there;
// --view opens it (the input, when the test passed). Exit 0 the test
// passes, 1 it fails, 2 bad input (unknown test id, ...).

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/replay_step.h"
#include "grader/runner.h"
#include "mesh/io.h"
#include "mesh/text.h"
#include "mesh/validate.h"

namespace dgp::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string id;
  std::string out = "dgp-replay";
  std::string track = "student";
  bool expected_files = false;
  bool view = false;
};

#ifdef DGP_VIEWER_PATH
constexpr const char* kViewer = DGP_VIEWER_PATH;
#else
constexpr const char* kViewer = nullptr;
#endif

// Replaces this process by the viewer on `path` (a mesh, or the replay's scene).
// \throw Error if it cannot.
[[noreturn]] void open_viewer(const std::string& path) {
  if (kViewer == nullptr) throw Error("--view: this build has no viewer (dgp-view)");
  std::cout.flush();
  execl(kViewer, "dgp-view", path.c_str(), static_cast<char*>(nullptr));
  throw Error(std::string("--view: cannot start ") + kViewer + " (" + std::strerror(errno) +
              "); build the viewer first: ./lab replay ID --view does, or the target dgp-view");
}

// DIR/ID.before.obj: the input after your operations before the failing one; and
// DIR/ID.view.json: the scene dgp-view replays the test's operations from, stopping there.
// Returns the scene's path.
std::string write_failing_step(const grader::TestCase& test, const grader::Task& task,
                               const Mesh& input, std::size_t failing, const fs::path& dir) {
  Mesh before = input;
  grader::execute_task(grader::first_operations(task, failing), before);
  const std::string before_path = (dir / (test.id + ".before.obj")).string();
  write_mesh(before, before_path);
  std::cout << "failing operation #" << failing + 1 << ": "
            << grader::describe(grader::local_ops_task(task).operations[failing])
            << "\nthe mesh just before it: " << before_path << '\n';
  const nlohmann::json scene = {
      {"mesh", test.id + ".input.obj"},
      {"display", {{"wireframe", true}, {"boundary", true}}},
      {"replay", {{"task", "task.json"}, {"stop_before", failing + 1}, {"track", task.track}}}};
  const std::string scene_path = (dir / (test.id + ".view.json")).string();
  std::ofstream(scene_path) << scene.dump(2) << '\n';
  return scene_path;
}

grader::TestCase find_test(const std::string& id) {
  for (grader::TestCase& test : grader::catalog()) {
    if (test.id == id) return std::move(test);
  }
  throw InvalidInput("no graded test '" + id + "' (run 'dgp grade --list' for the ids)");
}

void print_outcomes(const grader::Expected& expected, const grader::LocalOpsResult& result) {
  const std::size_t n = result.outcomes.size();
  std::cout << "ran " << n << " of " << expected.operations.size() << " operations";
  std::size_t refused = 0;
  for (const grader::Outcome& outcome : result.outcomes)
    refused += outcome.status == grader::OutcomeStatus::Refused;
  std::cout << " (" << refused << " refused)\n";
  if (n > 0 && !result.outcomes.back().message.empty())
    std::cout << "last: " << grader::to_string(result.outcomes.back().status) << ": "
              << terminal_safe(result.outcomes.back().message) << '\n';
}

// A6: the test's queries answered by the track in this process, judged like the grader.
int replay_queries(const grader::TestCase& test, const Mesh& input, const std::string& input_path,
                   const ReplayArgs& args) {
  const grader::QueriesTask payload{grader::query_spec(test).make_queries(input, test.seed)};
  grader::Task task = grader::make_task(test, args.track);
  grader::set_queries_task(task, payload);
  grader::write_task(task, fs::path(args.out) / "task.json");
  Mesh mesh = input;
  const grader::QueriesResult result =
      grader::queries_result(grader::execute_task(task, mesh), payload.queries.size());
  std::cout << test.id << ": " << test.title << "\nseed " << test.seed << "\ninput: " << input_path
            << "\nanswered " << result.answers.size() << " of " << payload.queries.size()
            << " queries\n";
  const grader::Verdict verdict = grader::judge_queries(test, input, payload.queries, result);
  std::cout << (verdict.passed ? "passed" : "FAILED: " + terminal_safe(verdict.reason)) << '\n';
  if (!verdict.passed) std::cout << terminal_safe_block(verdict.details, "");
  if (args.view) open_viewer(input_path);
  return verdict.passed ? kSuccess : kInvalid;
}

// A2: the test's scheme run by the track in this process, judged like the grader.
int replay_subdivision(const grader::TestCase& test, const Mesh& input,
                       const std::string& input_path, const ReplayArgs& args) {
  const bool from_files = args.expected_files || !grader::reference_available();
  const grader::Expected expected =
      from_files ? grader::load_expected(test, input, grader::default_expected_dir())
                 : grader::compute_expected(test, input);
  const fs::path dir = args.out;
  write_mesh(expected.mesh, (dir / (test.id + ".expected.obj")).string());
  const grader::SubdivisionSpec& spec = grader::subdivision_spec(test);
  grader::Task task = grader::make_task(test, args.track);
  grader::set_subdivision_task(task, {std::string(spec.scheme->name), spec.settings});
  grader::write_task(task, dir / "task.json");
  Mesh yours = input;
  const grader::SubdivisionResult result =
      grader::subdivision_result(grader::execute_task(task, yours));
  std::cout << test.id << ": " << test.title << "\nseed " << test.seed << "\ninput: " << input_path
            << "\nran: " << grader::to_string(result.status) << '\n';
  const std::string yours_path = (dir / (test.id + ".yours.obj")).string();
  if (validate(yours).ok()) write_mesh(yours, yours_path);
  const std::optional<Mesh> previous = grader::subdivision_previous_level(test, input);
  const grader::Verdict verdict = grader::judge_subdivision(
      test, expected.mesh, previous ? &*previous : nullptr, result, yours);
  std::cout << (verdict.passed ? "passed" : "FAILED: " + terminal_safe(verdict.reason)) << '\n';
  if (!verdict.passed) std::cout << terminal_safe_block(verdict.details, "");
  if (args.view) open_viewer(fs::exists(yours_path) ? yours_path : input_path);
  return verdict.passed ? kSuccess : kInvalid;
}

int run_replay(const ReplayArgs& args) {
  const grader::TestCase test = find_test(args.id);
  const fs::path dir = args.out;
  fs::create_directories(dir);
  const std::string input_path = (dir / (test.id + ".input.obj")).string();
  write_mesh(grader::make_input(test), input_path);
  const Mesh input = read_mesh(input_path).mesh;
  if (grader::is_query_test(test)) return replay_queries(test, input, input_path, args);
  if (grader::is_subdivision_test(test)) return replay_subdivision(test, input, input_path, args);
  const bool from_files = args.expected_files || !grader::reference_available();
  const grader::Expected expected =
      from_files ? grader::load_expected(test, input, grader::default_expected_dir())
                 : grader::compute_expected(test, input);
  write_mesh(expected.mesh, (dir / (test.id + ".expected.obj")).string());
  const grader::Task task = grader::make_task(test, input, expected.operations, args.track);
  grader::write_task(task, dir / "task.json");
  Mesh yours = input;
  const grader::LocalOpsResult result = grader::execute_local_ops(task, yours);
  std::cout << test.id << ": " << test.title << "\nseed " << test.seed << "\ninput: " << input_path
            << '\n';
  print_outcomes(expected, result);
  if (validate(yours).ok()) write_mesh(yours, (dir / (test.id + ".yours.obj")).string());
  const grader::Verdict verdict = grader::judge_local_ops(test, input, expected, result, yours);
  std::cout << (verdict.passed ? "passed" : "FAILED: " + terminal_safe(verdict.reason)) << '\n';
  std::string view_path = input_path;
  if (!verdict.passed) {
    std::cout << terminal_safe_block(verdict.details, "");
    if (!expected.operations.empty())
      view_path = write_failing_step(
          test, task, input, grader::failing_operation(test, task, input, expected, result), dir);
  }
  if (kViewer && !args.view)
    std::cout << "(add --view to open " << (verdict.passed ? "it" : "the failing step")
              << " in dgp-view)\n";
  if (args.view) open_viewer(view_path);
  return verdict.passed ? kSuccess : kInvalid;
}

}  // namespace

Command add_replay_command(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub =
      app.add_subcommand("replay", "Reproduce one graded test and show its first mismatch.");
  sub->add_option("TEST-ID", args->id, "the test's id, as 'dgp grade' printed it")->required();
  sub->add_option("-o,--out", args->out,
                  "folder for the input, expected and result meshes (default dgp-replay)");
  sub->add_option("--track", args->track, "whose functions to run: student (default) or reference")
      ->check(CLI::IsMember({"student", "reference"}));
  sub->add_flag("--expected-files", args->expected_files,
                "use tests/expected even when the reference is linked");
  sub->add_flag("--view", args->view,
                "then open the failing step (or the input) in the viewer (dgp-view)");
  sub->footer(
      "Writes DIR/TEST-ID.input.obj, DIR/TEST-ID.expected.obj, DIR/task.json and, when your result "
      "is\n"
      "valid, DIR/TEST-ID.yours.obj. Your function runs in this process under checked Ops.\n"
      "A failed test also writes DIR/TEST-ID.before.obj (the mesh just before the failing\n"
      "operation) and DIR/TEST-ID.view.json, which --view opens: dgp-view runs the test's own\n"
      "operations and stops before the failing one, its edge or face selected.\n"
      "Exit status: 0 the test passes, 1 it fails, 2 bad input (unknown id, no expected results).");
  return {sub, [args] { return run_guarded(args->id, [&] { return run_replay(*args); }); }};
}

}  // namespace dgp::cli
