// dgp compare A B [--samples N] [--seed S] [--json]: the distance between two meshes
// (Hausdorff both ways, mean, RMS: area-uniform samples plus vertices, relative to the
// bounding-box diagonal of A), whether they intersect (query/self_intersection.h:
// intersections) and their quality tables side by side.

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "mesh/quality.h"
#include "query/distance.h"
#include "query/self_intersection.h"

namespace dgp::cli {
namespace {

struct CompareArgs {
  std::string a, b;
  std::size_t samples = 100000;
  std::uint64_t seed = 1;
  bool json = false;
};

// A quality table row: its label (empty for a heading) and its value lines.
struct TableRow {
  std::string label;
  std::vector<std::string> values;
};

// Splits format_quality_table's text into rows: "  label<pad>value" lines, continuation
// lines (blank label) of a wrapped value, and headings (no indent).
std::vector<TableRow> table_rows(const std::string& table) {
  constexpr std::size_t kValueColumn = 24;  // "  %-22s" in format_quality_table
  std::vector<TableRow> rows;
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  ", 0) != 0) {
      rows.push_back({"", {line}});
      continue;
    }
    std::string label = line.substr(0, std::min(kValueColumn, line.size()));
    std::string value = line.size() > kValueColumn ? line.substr(kValueColumn) : "";
    label.erase(label.find_last_not_of(' ') + 1);
    label.erase(0, label.find_first_not_of(' ') == std::string::npos
                       ? label.size()
                       : label.find_first_not_of(' '));
    if (label.empty() && !rows.empty())
      rows.back().values.push_back(value);
    else
      rows.push_back({label, {value}});
  }
  return rows;
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + "  " : text + std::string(width - text.size() + 2, ' ');
}

// Both meshes' tables in one: label, A's value, B's value (rows matched by position, as
// both come from the same formatter).
std::string side_by_side(const Mesh& a, const Mesh& b) {
  const std::vector<TableRow> left = table_rows(format_quality_table(topology(a), quality(a)));
  const std::vector<TableRow> right = table_rows(format_quality_table(topology(b), quality(b)));
  std::size_t width = 1;
  for (const TableRow& row : left)
    if (!row.label.empty())
      for (const std::string& value : row.values) width = std::max(width, value.size());
  std::string out = pad("", 24) + pad("A", width) + "B\n";
  for (std::size_t i = 0; i < left.size() && i < right.size(); ++i) {
    const TableRow &l = left[i], &r = right[i];
    if (l.label.empty()) {
      out += l.values.front() + '\n';
      continue;
    }
    const std::size_t lines = std::max(l.values.size(), r.values.size());
    for (std::size_t k = 0; k < lines; ++k) {
      const std::string lv = k < l.values.size() ? l.values[k] : "";
      const std::string rv = k < r.values.size() ? r.values[k] : "";
      out += "  " + pad(k == 0 ? l.label : "", 20) + pad(lv, width) + rv + '\n';
    }
  }
  return out;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

nlohmann::ordered_json compare_json(const CompareArgs& args, const query::MeshDistance& d,
                                    const std::vector<query::FacePair>& crossing) {
  return {{"a", args.a},
          {"b", args.b},
          {"hausdorff", d.relative(d.hausdorff)},
          {"hausdorff_a_to_b", d.relative(d.hausdorff_a_to_b)},
          {"hausdorff_b_to_a", d.relative(d.hausdorff_b_to_a)},
          {"mean", d.relative(d.mean)},
          {"rms", d.relative(d.rms)},
          {"diagonal", d.diagonal},
          {"samples", d.samples},
          {"seed", d.seed},
          {"intersect", !crossing.empty()},
          {"intersecting_pairs", crossing.size()}};
}

// "no", or "yes: N face pairs, e.g. face F of A and face G of B at (x, y, z)".
std::string intersection_line(const std::vector<query::FacePair>& crossing) {
  if (crossing.empty()) return "no";
  char point[96];
  const query::FacePair& first = crossing.front();
  std::snprintf(point, sizeof point, "(%.9g, %.9g, %.9g)", first.point.x, first.point.y,
                first.point.z);
  return "yes: " + std::to_string(crossing.size()) +
         (crossing.size() == 1 ? " face pair" : " face pairs") + ", e.g. face " +
         std::to_string(first.a) + " of A and face " + std::to_string(first.b) + " of B at " +
         point;
}

// load_mesh, and \throw IOError naming the file when the mesh has no faces (exit 2).
Mesh load_with_faces(const std::string& file) {
  Mesh mesh = load_mesh(file);
  if (mesh.n_faces() == 0) throw IOError(file, "", "the mesh has no faces (no surface to measure)");
  return mesh;
}

int run_compare(const CompareArgs& args) {
  const Mesh a = load_with_faces(args.a);
  const Mesh b = load_with_faces(args.b);
  const query::MeshDistance d = query::mesh_distance(a, b, {args.samples, args.seed});
  const std::vector<query::FacePair> crossing = query::intersections(a, b);
  if (args.json) {
    std::cout << compare_json(args, d, crossing).dump(2) << '\n';
    return kSuccess;
  }
  std::cout << "A: " << args.a << " (" << count_summary(a) << ")\n"
            << "B: " << args.b << " (" << count_summary(b) << ")\n"
            << "distance, relative to the bounding-box diagonal of A (" << number(d.diagonal)
            << "); " << d.samples << " samples per side plus vertices, seed " << d.seed << '\n'
            << "  hausdorff             " << number(d.relative(d.hausdorff)) << '\n'
            << "  hausdorff A to B      " << number(d.relative(d.hausdorff_a_to_b)) << '\n'
            << "  hausdorff B to A      " << number(d.relative(d.hausdorff_b_to_a)) << '\n'
            << "  mean                  " << number(d.relative(d.mean)) << '\n'
            << "  rms                   " << number(d.relative(d.rms)) << '\n'
            << "intersect: " << intersection_line(crossing) << '\n'
            << side_by_side(a, b);
  return kSuccess;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Hausdorff, mean and RMS distance of two meshes and their quality side by side.");
  sub->add_option("A", args->a, "first mesh file (distances are relative to its diagonal)")
      ->required();
  sub->add_option("B", args->b, "second mesh file")->required();
  sub->add_option("--samples", args->samples, "area-uniform points per mesh (default 100000)")
      ->check(CLI::Range(std::size_t(1), std::size_t(100'000'000)));
  sub->add_option("--seed", args->seed, "random seed of the sampling (default 1)");
  sub->add_flag("--json", args->json,
                "print one JSON object: hausdorff, hausdorff_a_to_b, hausdorff_b_to_a, mean, "
                "rms (relative to A's diagonal), diagonal, samples, seed, intersect, "
                "intersecting_pairs");
  sub->footer(
      "Each mesh contributes SAMPLES points drawn uniformly by area plus its vertices; each\n"
      "point's distance to the other mesh is exact. Mean and RMS are over both sides' points.\n"
      "'intersect' says whether a face of A and a face of B share a point (exact test).\n"
      "Exit status: 0 compared, 1 a file is not a manifold mesh, 2 unreadable file, a mesh\n"
      "without faces or bad usage.");
  return {sub, [args] { return run_guarded(args->a, [&] { return run_compare(*args); }); }};
}

}  // namespace dgp::cli
