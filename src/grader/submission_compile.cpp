// Compiling, checking and linking the taken files, each step a sandboxed command with the
// build's own recipe (submission_config.json, written by sandbox.cmake).
#include <fstream>
#include <mutex>

#include <nlohmann/json.hpp>

#include "grader/submission_internal.h"
#include "mesh/errors.h"

#ifndef DGP_SUBMISSION_CONFIG
#error "compile with -DDGP_SUBMISSION_CONFIG=<path of submission_config.json>"
#endif

namespace dgp::grader::detail {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxObjectFile = std::uintmax_t{64} << 20;
#ifdef DGP_SANITIZED_BUILD
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

std::vector<std::string> strings(const nlohmann::json& json, const char* key) {
  std::vector<std::string> result;
  for (const auto& item : json.at(key)) {
    if (!item.get<std::string>().empty()) result.push_back(item.get<std::string>());
  }
  return result;
}

SubmissionConfig load_config(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("submission_config: no submission recipe at " + path.string());
  const auto json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    throw Error("submission_config: unreadable recipe " + path.string());
  }
  SubmissionConfig config;
  config.source_dir = json.at("source_dir").get<std::string>();
  std::error_code error;
  config.compiler = fs::canonical(json.at("compiler").get<std::string>(), error);
  if (error) config.compiler = json.at("compiler").get<std::string>();
  config.manifest = strings(json, "manifest");
  config.include_dirs = strings(json, "include_dirs");
  config.compile_args = strings(json, "cxx_flags");
  for (const auto& name : strings(json, "definitions")) config.compile_args.push_back("-D" + name);
  for (const auto& dir : config.include_dirs) config.compile_args.push_back("-I" + dir);
  // A warning in a submission is the student's business, not a failed build.
  for (const auto& option : strings(json, "options")) {
    if (option.rfind("-Werror", 0) != 0) config.compile_args.push_back(option);
  }
  config.compile_args.push_back("-fdiagnostics-color=never");
  config.student_objects = strings(json, "student_objects");
  config.main_objects = strings(json, "main_objects");
  config.reference_local_ops_objects = strings(json, "reference_local_ops_objects");
  config.link_flags = strings(json, "link_flags");
  config.link_inputs = strings(json, "link_inputs");
  return config;
}

SandboxSpec tool_spec(const fs::path& build_dir) {
  SandboxSpec spec;
  spec.work_dir = build_dir;
  spec.limits.cpu_seconds = 60;
  spec.limits.wall_seconds = 120;
  spec.limits.memory_bytes = std::size_t{4} << 30;
  spec.limits.output_bytes = std::size_t{256} << 10;
  return spec;
}

// The stub object of manifest file `name` (or track_side.cpp) in this build.
std::string built_object(const SubmissionConfig& config, const std::string& name) {
  const std::string suffix = "/" + name + ".o";
  for (const auto& object : config.student_objects) {
    if (object.size() >= suffix.size() &&
        object.compare(object.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return object;
    }
  }
  return "";
}

}  // namespace

const SubmissionConfig& submission_config() {
  static std::once_flag once;
  static SubmissionConfig config;
  static std::string failure;
  std::call_once(once, [] {
    try {
      config = load_config(DGP_SUBMISSION_CONFIG);
    } catch (const nlohmann::json::exception& e) {
      failure = std::string("submission_config: bad recipe (") + e.what() + ")";
    } catch (const Error& e) {
      failure = e.what();
    }
  });
  if (!failure.empty()) throw Error(failure);
  return config;
}

// Compiles build_dir/name into build_dir/name.o. Returns "" or the compiler's first errors.
std::string compile_file(const SubmissionConfig& config, const fs::path& build_dir,
                         const std::string& name) {
  auto spec = tool_spec(build_dir);
  spec.argv = {config.compiler.string()};
  spec.argv.insert(spec.argv.end(), config.compile_args.begin(), config.compile_args.end());
  spec.argv.insert(spec.argv.end(), {"-c", name, "-o", name + ".o"});
  for (const auto& dir : config.include_dirs) spec.read_only.push_back(dir);
  const auto outcome = run_sandboxed(spec);
  if (outcome.exited_cleanly()) return "";
  if (outcome.exit_code > 0 && !outcome.output.empty()) return first_lines(outcome.output, 20);
  return "the compiler " + outcome.describe() + "\n" + first_lines(outcome.output, 20);
}

// Reads build_dir/name.o and checks its symbols: "" or the offences.
std::string check_object(const SubmissionConfig&, const fs::path& build_dir,
                         const std::string& name) {
  const fs::path path = build_dir / (name + ".o");
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (error || size > kMaxObjectFile || fs::is_symlink(path))
    return name + ": its object file is missing or larger than 64 MiB\n";
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    return check_object_symbols(read_object(bytes), name, kSanitizedBuild);
  } catch (const InvalidInput& invalid) {
    return name + ": its symbols cannot be read (" + invalid.what() + ")\n";
  }
}

namespace {

// Links build_dir/`output` from the runner's main, the student objects (taken files
// compiled, the stubs for the others), `extra` objects and the runner's libraries.
std::string link_one(const SubmissionConfig& config, const fs::path& build_dir,
                     const SubmissionBuild& build, const std::string& output,
                     const std::vector<std::string>& extra) {
  auto spec = tool_spec(build_dir);
  spec.argv = {config.compiler.string()};
  spec.argv.insert(spec.argv.end(), config.link_flags.begin(), config.link_flags.end());
  spec.argv.insert(spec.argv.end(), {"-o", output});
  std::vector<std::string> inputs = config.main_objects;
  for (const auto& name : config.manifest) {
    const bool taken = std::find(build.taken_files.begin(), build.taken_files.end(), name) !=
                       build.taken_files.end();
    inputs.push_back(taken ? (build_dir / (name + ".o")).string() : built_object(config, name));
  }
  inputs.push_back(built_object(config, "track_side.cpp"));
  inputs.insert(inputs.end(), extra.begin(), extra.end());
  inputs.insert(inputs.end(), config.link_inputs.begin(), config.link_inputs.end());
  for (const auto& input : inputs) {
    spec.argv.push_back(input);
    if (fs::path(input).is_absolute()) spec.read_only.push_back(input);
  }
  spec.argv.push_back("-pthread");
  const auto outcome = run_sandboxed(spec);
  if (outcome.exited_cleanly()) return "";
  return "the linker " + outcome.describe() + " (" + output + ")\n" +
         first_lines(outcome.output, 20);
}

}  // namespace

// Links build_dir/dgp-runner and, when this build has the reference's local operations,
// build_dir/dgp-runner-reference-ops from the same student objects plus those (the tests
// graded on the reference's split and flip run there). "" or the linker's errors.
std::string link_runner(const SubmissionConfig& config, const fs::path& build_dir,
                        const SubmissionBuild& build) {
  if (std::string errors = link_one(config, build_dir, build, "dgp-runner", {}); !errors.empty())
    return errors;
  if (config.reference_local_ops_objects.empty()) return "";
  return link_one(config, build_dir, build, "dgp-runner-reference-ops",
                  config.reference_local_ops_objects);
}

}  // namespace dgp::grader::detail
