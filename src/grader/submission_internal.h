#pragma once
// Private pieces of the submission intake (submission*.cpp, symbols.cpp).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grader/runner_filter.h"
#include "grader/sandbox.h"
#include "grader/submission.h"

namespace dgp::grader::detail {

// The recipe CMake wrote into the build dir (sandbox.cmake: submission_config.json).
struct SubmissionConfig {
  std::filesystem::path source_dir;
  std::filesystem::path compiler;                // resolved to the real file
  std::vector<std::string> manifest;             // "student/local_ops.cpp"
  std::vector<std::string> compile_args;         // flags, -D, -I, options (no -Werror)
  std::vector<std::string> include_dirs;         // read-only in the sandbox
  std::vector<std::string> system_include_dirs;  // the compiler's own (<vector>, ...)
  std::vector<std::string> student_objects;      // this build's stubs and track_side.o
  std::vector<std::string> main_objects;
  // The reference's local operations and their registrar; empty in the student release.
  std::vector<std::string> reference_local_ops_objects;
  std::vector<std::string> link_flags;
  std::vector<std::string> link_inputs;  // after the student's objects, in order
};

// Loaded once. \throw Error when the build has no recipe (the grader was not configured).
const SubmissionConfig& submission_config();

constexpr std::size_t kMaxSubmittedFile = std::size_t{1} << 20;

// Copies the manifest files of `submission` (folder or zip) into `build_dir` (same
// relative paths) and fills taken/ignored/missing_files. Returns "" or why the intake
// failed (then failed_step is "intake").
std::string take_files(const std::filesystem::path& submission,
                       const std::filesystem::path& work_dir,
                       const std::filesystem::path& build_dir,
                       const std::vector<std::string>& manifest, SubmissionBuild& build);

// The three sandboxed steps, run in build_dir; each returns "" or what went wrong.
// compile_file: build_dir/name -> name.o, or the compiler's first errors; `refused` is set
// when the compile read a file outside read_roots() (then the message names it, and no
// compiler output that could quote it is kept).
std::string compile_file(const SubmissionConfig& config, const std::filesystem::path& build_dir,
                         const std::string& name, const std::vector<std::string>& taken_files,
                         bool& refused);
// check_object: build_dir/name.o through read_object() and check_object_symbols().
std::string check_object(const SubmissionConfig& config, const std::filesystem::path& build_dir,
                         const std::string& name);
// link_runner: build_dir/dgp-runner, and build_dir/dgp-runner-reference-ops when the
// recipe has the reference's local operations, or the linker's first errors.
std::string link_runner(const SubmissionConfig& config, const std::filesystem::path& build_dir,
                        const SubmissionBuild& build);

// One symbol of a relocatable object: its demangled name and how it is bound.
struct ObjectSymbol {
  std::string name;
  bool defined = false;
  bool local = false;  // internal linkage: never visible outside the object
  bool weak = false;
  bool comdat = false;  // in a COMDAT group: an inline function's or a template's instance
  bool ifunc = false;   // a GNU indirect function (its resolver runs at load time)
};
struct ObjectFile {
  std::vector<ObjectSymbol> symbols;
  std::vector<std::string> sections;  // names, in section order
};

// Parses an ELF64 relocatable object. \throw InvalidInput when `bytes` is not one, or an
// offset in it points outside the file. [O(size)]
ObjectFile read_object(const std::string& bytes);

// The verdict of the symbol check on one student object: "" when clean, else one line per
// offence naming `file` and the demangled symbol or section. `sanitized`: the sanitizers'
// module constructors are expected. [O(symbols)]
std::string check_object_symbols(const ObjectFile& object, const std::string& file, bool sanitized);

// Where a submission's compile may read: directories (the recipe's include directories and
// the compiler's system ones) and files (the taken ones in build_dir), each as given and
// as its real path.
struct ReadRoots {
  std::vector<std::filesystem::path> dirs;
  std::vector<std::filesystem::path> files;
};
ReadRoots read_roots(const SubmissionConfig& config, const std::filesystem::path& build_dir,
                     const std::vector<std::string>& taken_files);

// The files of a make rule "target: file file\ with\ space ...", or nullopt when `text`
// is not a rule for `target`. [O(size)]
std::optional<std::vector<std::string>> parse_dependencies(const std::string& text,
                                                           const std::string& target);
// The same read from `path`; nullopt when it is missing, not a regular file or not such a rule.
std::optional<std::vector<std::string>> read_dependency_file(const std::filesystem::path& path,
                                                             const std::string& target);

// The files of `files` (relative ones to build_dir) outside `roots`, lexically normalised,
// each once. `skip_missing`: a file that does not exist was not read (a scan with -MG
// lists the headers it did not find).
std::vector<std::string> refused_reads(const std::vector<std::string>& files,
                                       const std::filesystem::path& build_dir,
                                       const ReadRoots& roots, bool skip_missing);

// The first `lines` lines of `text`.
std::string first_lines(const std::string& text, std::size_t lines);

}  // namespace dgp::grader::detail
