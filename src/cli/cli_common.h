#pragma once
// What every `dgp` subcommand shares: exit codes, the one-line error report, loading a mesh
// file so that an unbuildable soup is told apart from an unreadable file, and writing an
// output file without ever losing the old one.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/builder.h"
#include "mesh/errors.h"
#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace CLI {
class App;
}

namespace dgp::cli {

// The contract of DESIGN.md: 0 success, 1 the mesh is invalid or a check failed,
// 2 bad input or usage (unreadable file, parse error, bad option).
enum ExitCode : int { kSuccess = 0, kInvalid = 1, kBadInput = 2 };

// A subcommand registered on the top-level app, and what to do when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns an ExitCode; may throw (run_guarded catches)
};

// The file parsed, but its soup is not a manifold mesh: exit 1.
class InvalidMeshError : public Error {
 public:
  // `problems` must not be empty; `total` counts those beyond the cap too.
  InvalidMeshError(const std::string& file, const std::vector<BuildProblem>& problems,
                   std::size_t total);
};

// Problems that mean the file's data is unusable (an index out of range, a NaN, a face of
// fewer than 3 corners) rather than a mesh that is not manifold: these are exit 2.
bool is_bad_data(BuildProblemKind kind);

// One builder problem as one line: "FILE: non-manifold edge: face 12: edge (3, 4) ...";
// the kind is left out when the message names it already.
std::string format_problem(const std::string& file, const BuildProblem& problem);

// A mesh file read and built, or the builder's problems when the soup is not a manifold
// mesh (then `built` is empty and `problems` lists every one found, up to the cap).
struct LoadResult {
  std::optional<BuildResult> built;
  std::vector<BuildProblem> problems;
  std::size_t total_problems = 0;
};

// Reads and builds a mesh file, keeping isolated vertices [O(file size log)].
// \throw IOError when it is unreadable, unparsable or its data is bad (exit 2).
LoadResult read_and_build(const std::string& path, std::size_t max_problems);

// read_and_build, and \throw InvalidMeshError when the soup is not a manifold mesh.
Mesh load_mesh(const std::string& path);

// Writes OUT through a temporary file next to it and renames it into place, so a failure
// leaves an existing OUT untouched. `write` receives the temporary path. \throw IOError.
void write_atomically(const std::string& out, const std::function<void(const std::string&)>& write);

// "V vertices, E edges, F faces".
std::string count_summary(const Mesh& mesh);

// Prints "dgp: error: MESSAGE" as one line on stderr (newlines in MESSAGE become "; ").
void print_error(const std::string& message);

// Runs a subcommand and turns every exception into one stderr line and an exit code:
// InvalidMeshError/BuildError -> 1, IOError/InvalidInput/any std::exception -> 2.
// `context` (usually the input file) prefixes messages that do not name a file already.
int run_guarded(const std::string& context, const std::function<int()>& body);

}  // namespace dgp::cli
