// dgp validate FILE: every builder problem or invariant violation of a mesh file, one per
// line on stdout, then a summary line. Exit 0 valid (geometric warnings alone keep 0),
// 1 invalid (including a soup the builder rejects as non-manifold), 2 unreadable.
// --self-intersections also looks for face pairs that intersect (query/self_intersection.h):
// any pair makes the exit status 1; --json prints that answer as one JSON object.

#include <cstddef>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "mesh/validate.h"
#include "query/self_intersection.h"

namespace dgp::cli {
namespace {

struct ValidateArgs {
  std::string file;
  bool allow_isolated = false;
  bool geometry = false;
  bool self_intersections = false;
  bool json = false;
  std::size_t max = 0;  // 0: list everything
};

void print_more(const std::string& file, std::size_t listed, std::size_t total) {
  if (total > listed) {
    std::cout << file << ": ... and " << total - listed << " more (raise --max to list them)\n";
  }
}

constexpr std::size_t kPairsListedByDefault = 10;

std::string self_intersection_point_text(const glm::dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return text;
}

// The face pairs, at most `max` of them (the first ten when 0), then the verdict line.
int report_self_intersections(const std::string& file, const Mesh& mesh, std::size_t max) {
  const std::vector<query::FacePair> pairs = query::self_intersections(mesh);
  const std::size_t listed = std::min(pairs.size(), max == 0 ? kPairsListedByDefault : max);
  for (std::size_t i = 0; i < listed; ++i)
    std::cout << file << ": faces " << pairs[i].a << " and " << pairs[i].b << " intersect at "
              << self_intersection_point_text(pairs[i].point) << '\n';
  print_more(file, listed, pairs.size());
  if (pairs.empty()) {
    std::cout << file << ": valid (" << count_summary(mesh) << "), no self-intersections\n";
    return kSuccess;
  }
  std::cout << file << ": self-intersecting (" << pairs.size()
            << (pairs.size() == 1 ? " face pair" : " face pairs") << "; " << count_summary(mesh)
            << ")\n";
  return kInvalid;
}

// --self-intersections --json: one object. "valid" is the halfedge validation; the pairs
// are looked for only on a valid mesh.
int run_validate_json(const ValidateArgs& args) {
  const std::size_t cap = args.max == 0 ? std::numeric_limits<std::size_t>::max() : args.max;
  nlohmann::ordered_json out{{"file", args.file}};
  const LoadResult loaded = read_and_build(args.file, cap);
  if (!loaded.built) {
    out["valid"] = false;
    out["problems"] = loaded.total_problems;
    std::cout << out.dump(2) << '\n';
    return kInvalid;
  }
  const Mesh& mesh = loaded.built->mesh;
  ValidateOptions options;
  options.allow_isolated_vertices = args.allow_isolated;
  options.max_violations = cap;
  const ValidationReport report = validate(mesh, options);
  out["valid"] = report.ok();
  out["violations"] = report.total;
  if (!report.ok()) {
    std::cout << out.dump(2) << '\n';
    return kInvalid;
  }
  const std::vector<query::FacePair> pairs = query::self_intersections(mesh);
  out["self_intersecting_pairs"] = pairs.size();
  nlohmann::ordered_json listed = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < pairs.size() && i < cap; ++i)
    listed.push_back({{"faces", {pairs[i].a, pairs[i].b}},
                      {"point", {pairs[i].point.x, pairs[i].point.y, pairs[i].point.z}}});
  out["pairs"] = listed;
  std::cout << out.dump(2) << '\n';
  return pairs.empty() ? kSuccess : kInvalid;
}

int report_build_problems(const std::string& file, const LoadResult& loaded) {
  for (const BuildProblem& problem : loaded.problems) {
    std::cout << format_problem(file, problem) << '\n';
  }
  print_more(file, loaded.problems.size(), loaded.total_problems);
  std::cout << file << ": invalid: not a manifold mesh (" << loaded.total_problems
            << (loaded.total_problems == 1 ? " problem" : " problems") << ")\n";
  return kInvalid;
}

void print_report(const std::string& file, const ValidationReport& report) {
  for (const Violation& violation : report.violations) {
    std::cout << file << ": " << (violation.severity == Severity::Warning ? "warning: " : "")
              << violation.to_string() << '\n';
  }
  print_more(file, report.violations.size(), report.total);
}

int run_validate(const ValidateArgs& args) {
  if (args.json) return run_validate_json(args);
  const std::size_t cap = args.max == 0 ? std::numeric_limits<std::size_t>::max() : args.max;
  const LoadResult loaded = read_and_build(args.file, cap);
  if (!loaded.built) return report_build_problems(args.file, loaded);
  const Mesh& mesh = loaded.built->mesh;

  ValidateOptions options;
  options.allow_isolated_vertices = args.allow_isolated;
  options.max_violations = cap;
  const ValidationReport report = validate(mesh, options);
  print_report(args.file, report);
  if (!report.ok()) {
    std::cout << args.file << ": invalid (" << report.total
              << (report.total == 1 ? " violation" : " violations") << ")\n";
    return kInvalid;
  }
  std::size_t warnings = 0;
  if (args.geometry) {
    GeometryOptions geometry_options;
    geometry_options.max_violations = cap;
    const ValidationReport geometry = validate_geometry(mesh, geometry_options);
    print_report(args.file, geometry);
    warnings = geometry.total;
  }
  if (args.self_intersections) {
    if (warnings > 0) std::cout << args.file << ": " << warnings << " geometric warnings\n";
    return report_self_intersections(args.file, mesh, args.max);
  }
  std::cout << args.file << ": valid (" << count_summary(mesh) << ")";
  if (warnings > 0) std::cout << ", " << warnings << " geometric warnings";
  std::cout << '\n';
  return kSuccess;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Check a mesh file: builder problems and every halfedge invariant.");
  sub->add_option("FILE", args->file, "mesh file (.obj, .off or .ply)")->required();
  sub->add_flag("--allow-isolated", args->allow_isolated,
                "accept vertices that no face uses (an error otherwise)");
  sub->add_flag("--geometry", args->geometry,
                "also report zero-area and folded faces, as warnings");
  CLI::Option* self = sub->add_flag(
      "--self-intersections", args->self_intersections,
      "also look for faces that intersect other than at the vertices or edge they share "
      "(exit 1 when any)");
  sub->add_flag("--json", args->json,
                "with --self-intersections: print one JSON object (file, valid, violations, "
                "self_intersecting_pairs, pairs: [{faces, point}])")
      ->needs(self);
  sub->add_option("--max", args->max,
                  "list at most N problems (default 0: list all; the first 10 face pairs)")
      ->check(CLI::NonNegativeNumber);
  sub->footer(
      "Every problem is printed on its own line: 'FILE: ELEMENT: INVARIANT: EXPLANATION', or\n"
      "'FILE: PROBLEM: face F: ...' for a soup the builder rejects. Vertices and faces are\n"
      "numbered from 0 in file order (an OBJ's 'f 1 2 3' names vertices 0, 1 and 2).\n"
      "--self-intersections: 'FILE: faces A and B intersect at (x, y, z)' per pair, found\n"
      "exactly (CGAL self_intersections' definition: neighbours meeting only at their shared\n"
      "vertex or edge do not count; non-triangle faces are fanned; a zero-area face is the\n"
      "union of its sides).\n"
      "Exit status: 0 valid (warnings alone keep 0), 1 invalid (non-manifold or broken\n"
      "invariants, or self-intersecting with --self-intersections), 2 unreadable file, bad\n"
      "data (index out of range, NaN) or bad usage.");
  return {sub, [args] { return run_guarded(args->file, [&] { return run_validate(*args); }); }};
}

}  // namespace dgp::cli
