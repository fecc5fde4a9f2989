// dgp validate FILE: every builder problem or invariant violation of a mesh file, one per
// line on stdout, then a summary line. Exit 0 valid (geometric warnings alone keep 0),
// 1 invalid (including a soup the builder rejects as non-manifold), 2 unreadable.

#include <cstddef>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "mesh/validate.h"

namespace dgp::cli {
namespace {

struct ValidateArgs {
  std::string file;
  bool allow_isolated = false;
  bool geometry = false;
  std::size_t max = 0;  // 0: list everything
};

void print_more(const std::string& file, std::size_t listed, std::size_t total) {
  if (total > listed) {
    std::cout << file << ": ... and " << total - listed << " more (raise --max to list them)\n";
  }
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
  sub->add_option("--max", args->max, "list at most N problems (default 0: list all)")
      ->check(CLI::NonNegativeNumber);
  sub->footer(
      "Every problem is printed on its own line: 'FILE: ELEMENT: INVARIANT: EXPLANATION', or\n"
      "'FILE: PROBLEM: face F: ...' for a soup the builder rejects. Vertices and faces are\n"
      "numbered from 0 in file order (an OBJ's 'f 1 2 3' names vertices 0, 1 and 2).\n"
      "Exit status: 0 valid (warnings alone keep 0), 1 invalid (non-manifold or broken\n"
      "invariants), 2 unreadable file, bad data (index out of range, NaN) or bad usage.");
  return {sub, [args] { return run_guarded(args->file, [&] { return run_validate(*args); }); }};
}

}  // namespace dgp::cli
