// dgp primitive NAME [--param key=value ...] [--jitter F --seed S] -o OUT, and
// dgp primitive --list: writes a generated mesh from the library's primitive catalog.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "mesh/io.h"
#include "mesh/primitives.h"

namespace dgp::cli {
namespace {

struct PrimitiveArgs {
  std::string name;
  std::vector<std::string> params;
  double jitter = 0;
  std::uint64_t seed = 1;
  std::string out;
  bool ascii = false;
  bool list = false;
};

// "key=value" with a finite number as value. \throw InvalidInput naming the argument.
std::map<std::string, double> parse_params(const std::vector<std::string>& params) {
  std::map<std::string, double> result;
  for (const std::string& param : params) {
    const std::size_t equals = param.find('=');
    const std::string key = param.substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : param.substr(equals + 1);
    char* end = nullptr;
    errno = 0;
    const double number = value.empty() ? 0 : std::strtod(value.c_str(), &end);
    if (key.empty() || value.empty() || *end != '\0' || errno != 0 || !std::isfinite(number)) {
      throw InvalidInput("--param '" + param + "': expected key=value with a finite number");
    }
    if (!result.emplace(key, number).second) {
      throw InvalidInput("--param '" + param + "': parameter '" + key + "' given twice");
    }
  }
  return result;
}

int print_catalog() {
  std::size_t width = 0;
  for (const PrimitiveInfo& info : primitive_catalog()) width = std::max(width, info.name.size());
  for (const PrimitiveInfo& info : primitive_catalog()) {
    std::cout << info.name << std::string(width + 2 - info.name.size(), ' ') << info.description
              << '\n';
    if (info.defaults.empty()) continue;
    std::cout << std::string(width + 2, ' ');
    const char* separator = "";
    for (const auto& [key, value] : info.defaults) {
      std::cout << separator << key << '=' << value;
      separator = " ";
    }
    std::cout << '\n';
  }
  return kSuccess;
}

int run_primitive(const PrimitiveArgs& args) {
  if (args.list) return print_catalog();
  if (args.name.empty() || args.out.empty()) {
    throw InvalidInput("primitive: NAME and -o OUT are required (or --list)");
  }
  if (!(args.jitter >= 0 && args.jitter < 0.5)) {
    std::ostringstream message;
    message << "--jitter " << args.jitter << ": must be in [0, 0.5) so the mesh stays embedded";
    throw InvalidInput(message.str());
  }
  MeshFormat format = format_from_path(args.out);  // fail before generating anything
  if (args.ascii && format == MeshFormat::PlyBinary) format = MeshFormat::PlyAscii;
  Mesh mesh = make_primitive(args.name, parse_params(args.params));
  if (args.jitter > 0) jitter(mesh, args.jitter, args.seed);
  write_atomically(args.out, [&](const std::string& path) { write_mesh(mesh, path, format); });
  std::cout << args.name << " -> " << args.out << " (" << count_summary(mesh) << ")\n";
  return kSuccess;
}

}  // namespace

Command add_primitive_command(CLI::App& app) {
  auto args = std::make_shared<PrimitiveArgs>();
  CLI::App* sub = app.add_subcommand("primitive", "Write a generated mesh (see --list).");
  CLI::Option* list =
      sub->add_flag("--list", args->list, "list the primitives, their parameters and defaults");
  sub->add_option("NAME", args->name, "primitive name, e.g. icosphere")->excludes(list);
  sub->add_option("--param,-p", args->params, "a parameter as key=value (repeatable)")
      ->excludes(list)
      ->allow_extra_args(false);
  CLI::Option* jitter_option =
      sub->add_option("--jitter", args->jitter,
                      "move each vertex randomly by up to F times its shortest edge (F < 0.5)")
          ->excludes(list);
  sub->add_option("--seed", args->seed, "seed of the jitter (default 1)")->needs(jitter_option);
  sub->add_option("-o,--output", args->out, "output mesh file (.obj, .off or .ply)")
      ->excludes(list);
  sub->add_flag("--ascii", args->ascii, "write PLY as ASCII (binary little-endian otherwise)");
  sub->footer("Exit status: 0 written or listed, 2 unknown primitive or parameter, bad usage.");
  return {sub, [args] { return run_guarded("", [&] { return run_primitive(*args); }); }};
}

}  // namespace dgp::cli
