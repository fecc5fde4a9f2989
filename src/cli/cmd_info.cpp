// dgp info FILE [--json]: counts, topology and quality statistics of a mesh.

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "mesh/quality.h"

namespace dgp::cli {
namespace {

struct InfoArgs {
  std::string file;
  bool json = false;
};

// The same numbers as the table; keys are the field names of Topology and QualityStats.
nlohmann::ordered_json info_json(const std::string& file, const Topology& t,
                                 const QualityStats& q) {
  nlohmann::ordered_json histogram = nlohmann::ordered_json::object();
  for (const auto& [valence, count] : q.valence_histogram) {
    histogram[std::to_string(valence)] = count;
  }
  return {{"file", file},
          {"vertices", t.vertices},
          {"edges", t.edges},
          {"faces", t.faces},
          {"boundary_loops", t.boundary_loops},
          {"components", t.components},
          {"euler_characteristic", t.euler_characteristic},
          {"genus", t.genus},
          {"triangle_mesh", t.triangle_mesh},
          {"valence_histogram", histogram},
          {"valence_deviation", q.valence_deviation},
          {"min_angle_degrees", q.min_angle_degrees},
          {"max_angle_degrees", q.max_angle_degrees},
          {"mean_angle_degrees", q.mean_angle_degrees},
          {"mean_edge_length", q.mean_edge_length},
          {"edge_length_stddev", q.edge_length_stddev},
          {"delaunay_fraction", q.delaunay_fraction},
          {"surface_area", q.surface_area}};
}

int run_info(const InfoArgs& args) {
  const Mesh mesh = load_mesh(args.file);
  const Topology t = topology(mesh);
  const QualityStats q = quality(mesh);
  if (args.json) {
    std::cout << info_json(args.file, t, q).dump(2) << '\n';
    return kSuccess;
  }
  std::string table = format_quality_table(t, q);
  if (!table.empty() && table.back() != '\n') table += '\n';
  std::cout << args.file << '\n' << table;
  return kSuccess;
}

}  // namespace

Command add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = app.add_subcommand(
      "info", "Print counts, genus, boundary loops, components and quality statistics of a mesh.");
  sub->add_option("FILE", args->file, "mesh file (.obj, .off or .ply)")->required();
  sub->add_flag("--json", args->json, "print the same numbers as one JSON object");
  sub->footer("Exit status: 0 printed, 1 not a manifold mesh, 2 unreadable file or bad usage.");
  return {sub, [args] { return run_guarded(args->file, [&] { return run_info(*args); }); }};
}

}  // namespace dgp::cli
