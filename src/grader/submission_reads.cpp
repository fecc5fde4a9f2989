// What a submission's compile read, judged against the places a submission may read: the
// framework's public include directories, the compiler's system headers and the submitted
// files. The compile steps write make-style dependency lists (the preprocessor's -MD/-M and
// the assembler's --MD); a file outside those places refuses the submission whatever the
// sandbox method, since under rlimits alone the compiler can open reference/ by path.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "grader/submission_internal.h"

namespace dgp::grader::detail {
namespace {

namespace fs = std::filesystem;

// Whether `path` is `root` or lies below it (both absolute and lexically normal).
bool is_under(const fs::path& path, const fs::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // the trailing "" of "/usr/include/"
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

bool is_allowed(const fs::path& path, const ReadRoots& roots) {
  return std::any_of(roots.dirs.begin(), roots.dirs.end(),
                     [&](const fs::path& dir) { return is_under(path, dir); }) ||
         std::find(roots.files.begin(), roots.files.end(), path) != roots.files.end();
}

// `path` and, when it resolves, its real path (symbolic links followed).
void add_both(std::vector<fs::path>& list, const fs::path& path) {
  list.push_back(path.lexically_normal());
  std::error_code error;
  const auto real = fs::canonical(path, error);
  if (!error && real != list.back()) list.push_back(real);
}

// A relative name without "..": what `#include "x.h"` of a missing header lists.
bool is_plain_name(const std::string& file) {
  const fs::path name(file);
  return name.is_relative() &&
         std::none_of(name.begin(), name.end(), [](const fs::path& part) { return part == ".."; });
}

}  // namespace

std::optional<std::vector<std::string>> parse_dependencies(const std::string& text,
                                                           const std::string& target) {
  if (text.compare(0, target.size() + 1, target + ":") != 0) return std::nullopt;
  std::vector<std::string> files;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) files.push_back(current);
    current.clear();
  };
  // Make's quoting as GCC and gas write it: "\ ", "\t" and "\#" for the character, "$$" for
  // '$', a backslash before a newline continues the line.
  for (std::size_t i = target.size() + 1; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (c == '\\' && (next == '\n' || next == '\r')) {
      flush();
      ++i;
    } else if (c == '\\' && (next == ' ' || next == '\t' || next == '#')) {
      current += next;
      ++i;
    } else if (c == '$' && next == '$') {
      current += '$';
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      flush();
    } else {
      current += c;
    }
  }
  flush();
  return files;
}

ReadRoots read_roots(const SubmissionConfig& config, const fs::path& build_dir,
                     const std::vector<std::string>& taken_files) {
  ReadRoots roots;
  for (const auto* list : {&config.include_dirs, &config.system_include_dirs}) {
    for (const auto& dir : *list) add_both(roots.dirs, fs::absolute(dir));
  }
  for (const auto& name : taken_files) add_both(roots.files, build_dir / name);
  return roots;
}

// A file outside the roots is refused both by how it is spelled ("..", /proc/self/cwd, which
// resolves differently in the compiler and here) and by where it really is (a symbolic link).
std::vector<std::string> refused_reads(const std::vector<std::string>& files,
                                       const fs::path& build_dir, const ReadRoots& roots,
                                       bool skip_missing) {
  std::vector<std::string> refused;
  for (const auto& file : files) {
    const fs::path spelled = build_dir / file;  // `file` may be absolute
    const fs::path path = spelled.lexically_normal();
    std::error_code error;
    const fs::path real = fs::canonical(spelled, error);
    std::error_code missing;
    // A header not found is the compile's own error, unless it is named by a path that
    // resolves differently in the compiler than here (absolute, "..", /proc/self/cwd).
    if (error && skip_missing && is_plain_name(file) &&
        !fs::exists(fs::symlink_status(path, missing)))
      continue;
    if (error || !is_allowed(path, roots) || !is_allowed(real, roots)) {
      // /proc/self/cwd/.. means the compiler's folder, not what "/.." normalises to.
      const std::string name = file.rfind("/proc/", 0) == 0 ? file : path.string();
      if (std::find(refused.begin(), refused.end(), name) == refused.end()) refused.push_back(name);
    }
  }
  return refused;
}

std::optional<std::vector<std::string>> read_dependency_file(const fs::path& path,
                                                             const std::string& target) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(path, error))) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return parse_dependencies(text.str(), target);
}

}  // namespace dgp::grader::detail
