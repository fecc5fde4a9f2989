// dgp replay TEST-ID [-o DIR] [--track T] [--view]: reproduces one graded test. Writes its
// input mesh into DIR and hands the test to its part (PartGrader::replay), which writes the
// task, the expected mesh and, when valid, yours, runs the track's function on it in this
// process under checked Ops, and prints the judge's verdict with the first mismatch. A
// failed A1 test also gets the mesh just before the failing operation and a scene that
// replays the test's operations in dgp-view up to there; --view opens what the part names
// (that scene, or a mesh). Exit 0 the test passes, 1 it fails, 2 bad input (unknown test
// id, ...).

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/part.h"
#include "mesh/io.h"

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
constexpr bool kHaveViewer = true;
#else
constexpr bool kHaveViewer = false;  // built without src/viewer (DGP_BUILD_VIEWER=OFF, no GLFW)
#endif

// Replaces this process by the viewer on `path` (a mesh, or the replay's scene).
// \throw Error if it cannot. Without a viewer there is no execl at all: a null path
// there fails -Werror=nonnull, even behind a check.
[[noreturn]] void open_viewer([[maybe_unused]] const std::string& path) {
#ifdef DGP_VIEWER_PATH
  std::cout.flush();
  execl(DGP_VIEWER_PATH, "dgp-view", path.c_str(), static_cast<char*>(nullptr));
  throw Error(std::string("--view: cannot start ") + DGP_VIEWER_PATH + " (" + std::strerror(errno) +
              "); build the viewer first: ./lab replay ID --view does, or the target dgp-view");
#else
  throw Error("--view: this build has no viewer (dgp-view)");
#endif
}

grader::TestCase find_test(const std::string& id) {
  for (grader::TestCase& test : grader::catalog()) {
    if (test.id == id) return std::move(test);
  }
  throw InvalidInput("no graded test '" + id + "' (run 'dgp grade --list' for the ids)");
}

int run_replay(const ReplayArgs& args) {
  const grader::TestCase test = find_test(args.id);
  grader::ReplayContext context;
  context.dir = args.out;
  fs::create_directories(context.dir);
  context.input_path = (context.dir / (test.id + ".input.obj")).string();
  write_mesh(grader::make_input(test), context.input_path);
  const Mesh input = read_mesh(context.input_path).mesh;
  context.track = args.track;
  context.expected_from_files = args.expected_files || !grader::reference_available();
  context.expected_dir = grader::default_expected_dir();
  context.viewer_available = kHaveViewer;
  context.view = args.view;
  const grader::ReplayVerdict verdict = grader::part_grader(test.part).replay(test, input, context);
  if (args.view) open_viewer(verdict.view_path);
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
