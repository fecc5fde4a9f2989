// dgp convert IN OUT [--ascii]: reads, builds (so it validates) and writes a mesh in the
// format of OUT's extension. OUT is replaced only once the new file is complete.

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "mesh/io.h"

namespace dgp::cli {
namespace {

struct ConvertArgs {
  std::string in;
  std::string out;
  bool ascii = false;
};

int run_convert(const ConvertArgs& args) {
  // An unknown output extension fails before any reading.
  MeshFormat format = format_from_path(args.out);
  if (args.ascii && format == MeshFormat::PlyBinary) format = MeshFormat::PlyAscii;
  const Mesh mesh = load_mesh(args.in);
  write_atomically(args.out, [&](const std::string& path) { write_mesh(mesh, path, format); });
  std::cout << args.in << " -> " << args.out << " (" << count_summary(mesh) << ")\n";
  return kSuccess;
}

}  // namespace

Command add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a mesh between OBJ, OFF and PLY (chosen by the file extensions).");
  sub->add_option("IN", args->in, "input mesh file (.obj, .off or .ply)")->required();
  sub->add_option("OUT", args->out, "output mesh file (.obj, .off or .ply)")->required();
  sub->add_flag("--ascii", args->ascii, "write PLY as ASCII (binary little-endian otherwise)");
  sub->footer(
      "The mesh goes through the builder, so a non-manifold input is refused. OUT is written\n"
      "to a temporary file next to it and renamed, so a failure never damages an old OUT.\n"
      "Exit status: 0 written, 1 input not a manifold mesh, 2 unreadable or unwritable file.");
  return {sub, [args] { return run_guarded(args->in, [&] { return run_convert(*args); }); }};
}

}  // namespace dgp::cli
