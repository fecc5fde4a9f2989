// Compiling, checking and linking the taken files, each step a sandboxed command with the
// build's own recipe (submission_config.json, written by sandbox.cmake).
#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>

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
  config.system_include_dirs = strings(json, "system_include_dirs");
  config.compile_args = strings(json, "cxx_flags");
  for (const auto& name : strings(json, "definitions")) config.compile_args.push_back("-D" + name);
  for (const auto& dir : config.include_dirs) config.compile_args.push_back("-I" + dir);
  // A warning in a submission is the student's business, not a failed build.
  for (const auto& option : strings(json, "options")) {
    if (option.rfind("-Werror", 0) != 0) config.compile_args.push_back(option);
  }
  config.compile_args.push_back("-fdiagnostics-color=never");
  // No source excerpts, and columns in bytes: GCC would read them from whatever file a
  // #line directive names, outside any list of the files it read.
  config.compile_args.push_back("-fno-diagnostics-show-caret");
  config.compile_args.push_back("-fdiagnostics-column-unit=byte");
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

namespace {

// The target of the dependency lists the compiler writes (-MT).
constexpr const char* kDependencyTarget = "dgp-submission";

std::string refusal(const std::string& name, const std::vector<std::string>& files,
                    const char* how) {
  std::string text;
  for (const auto& file : files) {
    text += name + ": refused: it reads " + file + " (" + how +
            "), outside the framework's include directories, the compiler's system headers "
            "and the submitted files\n";
  }
  return text;
}

// Why the compiler stopped ("x.cpp:3:10: fatal error: y.h: No such file or directory"),
// without the diagnostics before it: with no list of the files it read, they could quote any.
// The compiler's own messages about its command line ("cc1plus: error: DIR: Permission
// denied") name only the recipe's directories, and say why an honest file failed too.
std::string fatal_lines(const std::string& output) {
  std::istringstream in(output);
  std::string line, kept;
  bool unreadable_dir = false;
  for (int count = 0; std::getline(in, line) && count < 5;) {
    const bool about_command_line = line.rfind("cc1plus: ", 0) == 0;
    if (line.find(": fatal error: ") == std::string::npos && !about_command_line) continue;
    if (about_command_line && line.find(": Permission denied") != std::string::npos)
      unreadable_dir = true;
    kept += line + "\n";
    ++count;
  }
  if (unreadable_dir) {
    kept +=
        "(the sandbox's user cannot read the framework's include directory: grade from a "
        "checkout that every user may read, or where bubblewrap works)\n";
  }
  return kept;
}

// The files named by the assembler's messages: those it was assembling ("F: Assembler
// messages:") other than `input`, and those it did not find ("file not found: F", "can't
// open F for reading"). These names are the submission's own text, not the files'.
std::vector<std::string> assembler_files(const std::string& output, const std::string& input) {
  std::vector<std::string> files;
  std::istringstream in(output);
  const auto between = [](const std::string& line, const std::string& before,
                          const std::string& after) -> std::string {
    const auto start = line.find(before);
    if (start == std::string::npos) return "";
    const auto from = start + before.size();
    const auto end = after.empty() ? line.size() : line.find(after, from);
    return end == std::string::npos ? "" : line.substr(from, end - from);
  };
  for (std::string line; std::getline(in, line);) {
    const std::string marker = ": Assembler messages:";
    if (line.size() > marker.size() &&
        line.compare(line.size() - marker.size(), marker.size(), marker) == 0) {
      if (auto file = line.substr(0, line.size() - marker.size()); file != input)
        files.push_back(file);
    }
    for (auto file : {between(line, "Error: file not found: ", ""),
                      between(line, "Error: can't open ", " for reading")}) {
      if (!file.empty()) files.push_back(file);
    }
  }
  return files;
}

SandboxSpec compiler_spec(const SubmissionConfig& config, const fs::path& build_dir,
                          std::initializer_list<std::string> step) {
  auto spec = tool_spec(build_dir);
  spec.argv = {config.compiler.string()};
  spec.argv.insert(spec.argv.end(), config.compile_args.begin(), config.compile_args.end());
  spec.argv.insert(spec.argv.end(), step);
  for (const auto& dir : config.include_dirs) spec.read_only.push_back(dir);
  return spec;
}

bool ran_to_the_end(const SandboxOutcome& outcome) {
  return outcome.exit_code >= 0 && outcome.signal == 0 && !outcome.timed_out;
}

// The #include scan: with missing headers listed (-MG), a path into reference/ that the
// sandbox hides (bubblewrap) is refused as it is where the sandbox shows it (rlimits).
std::string scan_includes(const SubmissionConfig& config, const fs::path& build_dir,
                          const std::string& name, const ReadRoots& roots, bool& refused) {
  const std::string list = name + ".scan.d";
  run_sandboxed(
      compiler_spec(config, build_dir, {"-M", "-MG", "-MT", kDependencyTarget, "-MF", list, name}));
  const auto files = read_dependency_file(build_dir / list, kDependencyTarget);
  std::error_code error;
  fs::remove(build_dir / list, error);
  if (!files) return "";  // the compile step below says why
  const auto outside = refused_reads(*files, build_dir, roots, true);
  refused = !outside.empty();
  return refusal(name, outside, "#include");
}

// build_dir/name -> name.s with the list of every file the preprocessor opened. The scan
// cannot stand for it: a submission may include differently when the scan's list exists.
std::string compile_to_assembly(const SubmissionConfig& config, const fs::path& build_dir,
                                const std::string& name, const ReadRoots& roots, bool& refused) {
  const std::string list = name + ".d";
  const auto outcome = run_sandboxed(
      compiler_spec(config, build_dir,
                    {"-S", "-MD", "-MT", kDependencyTarget, "-MF", list, name, "-o", name + ".s"}));
  const auto files = ran_to_the_end(outcome)
                         ? read_dependency_file(build_dir / list, kDependencyTarget)
                         : std::nullopt;
  if (files) {
    const auto outside = refused_reads(*files, build_dir, roots, false);
    refused = !outside.empty();
    if (refused) return refusal(name, outside, "#include");
  }
  if (outcome.exited_cleanly()) return "";
  if (files && outcome.exit_code > 0 && !outcome.output.empty())
    return first_lines(outcome.output, 20);
  return "the compiler " + outcome.describe() + "\n" + fatal_lines(outcome.output);
}

// name.s -> name.o with the assembler's list of what it read: its input, and the source's
// name from the first .file directive (not read). Anything else came from .include or
// .incbin, in inline asm or slipped into a directive (a section attribute's name).
std::string assemble(const SubmissionConfig& config, const fs::path& build_dir,
                     const std::string& name, bool& refused) {
  const std::string input = name + ".s", list = name + ".as.d", object = name + ".o";
  auto spec = tool_spec(build_dir);
  spec.argv = {config.compiler.string(), "-c",  "-x", "assembler",
               "-Wa,--MD," + list,       input, "-o", object};
  const auto outcome = run_sandboxed(spec);
  const std::string source_name = fs::path(name).filename().string();
  std::vector<std::string> read;
  const auto add = [&](const std::string& file) {
    const auto path = (build_dir / file).lexically_normal().string();
    if (std::find(read.begin(), read.end(), path) == read.end()) read.push_back(path);
  };
  if (outcome.exited_cleanly()) {
    const auto files = read_dependency_file(build_dir / list, object);
    refused = !files;
    if (!files) return name + ": refused: the assembler wrote no list of the files it read\n";
    for (const auto& file : *files) {
      if (file != input && file != source_name) add(file);
    }
  } else {
    // gas writes no list when it fails, and its messages quote what it could not assemble:
    // the submission's assembly is refused, naming only the files it asked for.
    for (const auto& file : assembler_files(outcome.output, input)) add(file);
    refused = true;
    if (read.empty()) {
      return name + ": refused: the assembler " + outcome.describe() +
             " on the submission's own assembly (inline asm, or a directive in an attribute); "
             "its messages are withheld: they can quote any file it read\n";
    }
  }
  refused = !read.empty();
  return refusal(name, read, "the assembler's .include or .incbin");
}

}  // namespace

// Compiles build_dir/name into build_dir/name.o in three sandboxed steps (scan, compile,
// assemble), each checked for files read outside the roots. Returns "" or why not.
std::string compile_file(const SubmissionConfig& config, const fs::path& build_dir,
                         const std::string& name, const std::vector<std::string>& taken_files,
                         bool& refused) {
  refused = false;
  const ReadRoots roots = read_roots(config, build_dir, taken_files);
  if (auto outside = scan_includes(config, build_dir, name, roots, refused); refused)
    return outside;
  if (auto errors = compile_to_assembly(config, build_dir, name, roots, refused); !errors.empty())
    return errors;
  return assemble(config, build_dir, name, refused);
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
