#include "cli/cli_common.h"

#include <filesystem>
#include <iostream>
#include <new>
#include <system_error>
#include <unistd.h>
#include <utility>

#include "mesh/io.h"
#include "mesh/text.h"

namespace dgp::cli {
namespace {

std::string invalid_mesh_message(const std::string& file, const std::vector<BuildProblem>& problems,
                                 std::size_t total) {
  std::string message = format_problem(file, problems.front());
  if (total > 1) {
    message +=
        " (and " + std::to_string(total - 1) + " more; 'dgp validate " + file + "' lists them)";
  }
  return message;
}

// The part of an IOError's message after "file:where: ", so it can be re-issued under
// another file name (the user never sees our temporary file's name).
std::string io_error_detail(const IOError& error) {
  const std::string message = error.what();
  std::size_t prefix = error.file().size() + 2;
  if (!error.where().empty()) prefix += error.where().size() + 1;
  return prefix <= message.size() ? message.substr(prefix) : message;
}

std::string with_context(const std::string& context, const std::string& message) {
  return context.empty() ? message : context + ": " + message;
}

}  // namespace

InvalidMeshError::InvalidMeshError(const std::string& file,
                                   const std::vector<BuildProblem>& problems, std::size_t total)
    : Error(invalid_mesh_message(file, problems, total)) {}

bool is_bad_data(BuildProblemKind kind) {
  return kind == BuildProblemKind::IndexOutOfRange ||
         kind == BuildProblemKind::NonFiniteCoordinate || kind == BuildProblemKind::TooFewVertices;
}

std::string format_problem(const std::string& file, const BuildProblem& problem) {
  // Some builder messages name their kind already; say it once.
  const std::string name = problem_name(problem.kind);
  if (problem.message.find(name) != std::string::npos) return file + ": " + problem.message;
  return file + ": " + name + ": " + problem.message;
}

LoadResult read_and_build(const std::string& path, std::size_t max_problems) {
  PolygonSoup soup = read_soup(path);
  BuildOptions options;
  options.isolated = IsolatedVertices::Keep;
  options.max_problems = max_problems;
  LoadResult result;
  try {
    result.built = build_mesh(std::move(soup), options);  // the positions move into the mesh
    return result;
  } catch (const BuildError& error) {
    result.problems = error.problems();
    result.total_problems = error.total();
  }
  // Bad data is a file that cannot be read as a mesh at all, not an invalid mesh.
  for (const BuildProblem& problem : result.problems) {
    if (is_bad_data(problem.kind)) {
      std::string what = std::string(problem_name(problem.kind)) + ": " + problem.message;
      if (result.total_problems > 1) {
        what += " (" + std::to_string(result.total_problems) + " problems in all)";
      }
      throw IOError(path, "", what);
    }
  }
  if (result.problems.empty()) {
    throw IOError(path, "", "the builder rejected the mesh without naming a problem");
  }
  return result;
}

Mesh load_mesh(const std::string& path) {
  LoadResult loaded = read_and_build(path, 100);
  if (!loaded.built) throw InvalidMeshError(path, loaded.problems, loaded.total_problems);
  return std::move(loaded.built->mesh);
}

void write_atomically(const std::string& out,
                      const std::function<void(const std::string&)>& write) {
  // Same directory as OUT, so the final rename cannot cross file systems.
  const std::string temporary = out + ".dgp-tmp-" + std::to_string(::getpid());
  std::error_code ignored;
  try {
    write(temporary);
  } catch (const IOError& error) {
    std::filesystem::remove(temporary, ignored);
    if (error.file() != temporary) throw;
    throw IOError(out, error.where(), io_error_detail(error));
  } catch (...) {
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code code;
  std::filesystem::rename(temporary, out, code);
  if (code) {
    std::filesystem::remove(temporary, ignored);
    throw IOError(out, "", "cannot replace the file (" + code.message() + ")");
  }
}

std::string count_summary(const Mesh& mesh) {
  return std::to_string(mesh.n_vertices()) + " vertices, " + std::to_string(mesh.n_edges()) +
         " edges, " + std::to_string(mesh.n_faces()) + " faces";
}

void print_error(const std::string& message) {
  std::string line;
  line.reserve(message.size());
  for (char c : message) {
    if (c == '\n') {
      line += "; ";
    } else if (c != '\r') {
      line += c;
    }
  }
  while (line.size() >= 2 && line.ends_with("; ")) line.resize(line.size() - 2);
  std::cerr << "dgp: error: " << terminal_safe(line) << '\n';  // may quote a file's name
}

int run_guarded(const std::string& context, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InvalidMeshError& error) {
    print_error(error.what());
    return kInvalid;
  } catch (const BuildError& error) {
    print_error(with_context(context, error.what()));
    return kInvalid;
  } catch (const IOError& error) {
    print_error(error.what());  // names the file and the location already
    return kBadInput;
  } catch (const std::bad_alloc&) {
    print_error(with_context(context, "out of memory"));
    return kBadInput;
  } catch (const std::filesystem::filesystem_error& error) {
    print_error(error.what());  // names the paths already
    return kBadInput;
  } catch (const std::exception& error) {
    print_error(with_context(context, error.what()));
    return kBadInput;
  } catch (...) {
    print_error(with_context(context, "unknown error"));
    return kBadInput;
  }
}

}  // namespace dgp::cli
