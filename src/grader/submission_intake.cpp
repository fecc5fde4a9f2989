// Taking the manifest files out of a submission. Nothing in it is trusted: a file is taken
// only when it is a regular file (never through a symbolic link) of at most 1 MiB at a
// manifest path; a zip is listed and extracted by unzip inside the sandbox, and only the
// manifest entries are extracted, each under a file-size limit.
#include <algorithm>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <set>
#include <signal.h>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "grader/submission_internal.h"

namespace dgp::grader::detail {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxZip = std::uintmax_t{64} << 20;
constexpr std::size_t kMaxEntries = 20000;

std::string mebibytes(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

// Why a member was not read: "" when it was; `too_large` for one over the size limit.
struct Unread {
  std::string why;
  bool too_large = false;
};

// Reads `path` without following a final symbolic link: `content` set, or why not.
Unread read_member(const fs::path& path, std::string& content) {
  const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {"cannot be read"};
  struct stat info {};
  Unread why;
  if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    why.why = "is not a regular file";
  } else if (static_cast<std::size_t>(info.st_size) > kMaxSubmittedFile) {
    why = {"is " + mebibytes(static_cast<std::uintmax_t>(info.st_size)) +
               "; a submitted file may be at most 1 MiB",
           true};
  } else {
    content.resize(static_cast<std::size_t>(info.st_size));
    const ssize_t n = read(fd, content.data(), content.size());
    if (n != info.st_size) why.why = "cannot be read";
  }
  close(fd);
  return why;
}

// Takes manifest file `name` from under `root`. Returns a failure ("" when none); a link
// or a non-regular file is only a warning, and the stub is used.
std::string take_one(const fs::path& root, const std::string& name, const fs::path& build_dir,
                     SubmissionBuild& build) {
  std::error_code error;
  fs::path path = root;
  for (const auto& part : fs::path(name)) {
    path /= part;
    const auto status = fs::symlink_status(path, error);
    if (!fs::exists(status)) {
      build.missing_files.push_back(name);
      return "";
    }
    if (fs::is_symlink(status)) {
      build.missing_files.push_back(name);
      build.warnings.push_back(name +
                               " is reached through a symbolic link: not taken, the "
                               "stub is used");
      return "";
    }
  }
  std::string content;
  const Unread unread = read_member(path, content);
  if (unread.too_large) return name + " " + unread.why;
  if (!unread.why.empty()) {
    build.missing_files.push_back(name);
    build.warnings.push_back(name + " " + unread.why + ": not taken, the stub is used");
    return "";
  }
  fs::create_directories((build_dir / name).parent_path());
  std::ofstream(build_dir / name, std::ios::binary) << content;
  build.taken_files.push_back(name);
  return "";
}

// The folder holding student/: the submission itself, or its single subfolder that does.
fs::path folder_root(const fs::path& folder) {
  std::error_code error;
  if (fs::is_directory(fs::symlink_status(folder / "student", error))) return folder;
  std::vector<fs::path> candidates;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (fs::is_directory(entry.symlink_status(error)) &&
        fs::is_directory(fs::symlink_status(entry.path() / "student", error))) {
      candidates.push_back(entry.path());
    }
  }
  return candidates.size() == 1 ? candidates.front() : folder;
}

std::string take_from_folder(const fs::path& folder, const fs::path& build_dir,
                             const std::vector<std::string>& manifest, SubmissionBuild& build) {
  const fs::path root = folder_root(folder);
  for (const auto& name : manifest) {
    if (auto failure = take_one(root, name, build_dir, build); !failure.empty()) return failure;
  }
  std::set<std::string> taken;
  for (const auto& name : build.taken_files) {
    taken.insert(fs::relative(root / name, folder).generic_string());
  }
  std::error_code error;
  auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied,
                                             error);
  for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_directory(error) && !it->is_symlink(error)) continue;
    const auto relative = fs::relative(it->path(), folder).generic_string();
    if (taken.count(relative) == 0) build.ignored_files.push_back(relative);
    if (build.ignored_files.size() >= kMaxEntries) break;
  }
  std::sort(build.ignored_files.begin(), build.ignored_files.end());
  return "";
}

}  // namespace

namespace {

SandboxOutcome run_unzip(const fs::path& dir, std::vector<std::string> args,
                         std::size_t file_bytes) {
  SandboxSpec spec;
  spec.argv = {"/usr/bin/unzip"};
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.work_dir = dir;
  spec.limits.cpu_seconds = 20;
  spec.limits.wall_seconds = 40;
  spec.limits.file_bytes = file_bytes;
  spec.limits.output_bytes = std::size_t{4} << 20;
  return run_sandboxed(spec);
}

// The entry names of the zip (unzip -Z1), or a failure.
std::string list_zip(const fs::path& dir, std::vector<std::string>& names) {
  const auto outcome = run_unzip(dir, {"-Z1", "submission.zip"}, 1 << 20);
  if (outcome.exit_code != 0 || outcome.output_truncated) {
    return "unreadable zip (" +
           (outcome.exit_code > 0 ? first_lines(outcome.output, 1) : outcome.describe()) + ")";
  }
  std::istringstream lines(outcome.output);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) names.push_back(line);
  }
  if (names.size() > kMaxEntries) return "the zip has more than 20000 entries";
  return "";
}

// The folder wrapping student/ in the zip: "" or "name/"; several is a failure.
std::string zip_prefix(const std::vector<std::string>& names,
                       const std::vector<std::string>& manifest, std::string& prefix) {
  std::set<std::string> prefixes;
  for (const auto& entry : names) {
    for (const auto& name : manifest) {
      if (entry == name) return prefix = "";
      if (entry.size() <= name.size() + 1 ||
          entry.compare(entry.size() - name.size(), name.size(), name) != 0) {
        continue;
      }
      const auto head = entry.substr(0, entry.size() - name.size());
      if (head.back() == '/' && head.find('/') == head.size() - 1 && head != "__MACOSX/") {
        prefixes.insert(head);
      }
    }
  }
  if (prefixes.size() > 1) {
    std::string list;
    for (const auto& p : prefixes) list += (list.empty() ? "" : ", ") + p;
    return "the zip holds several folders with student files (" + list + "): submit one";
  }
  prefix = prefixes.empty() ? "" : *prefixes.begin();
  return "";
}

std::string take_from_zip(const fs::path& zip, const fs::path& work_dir, const fs::path& build_dir,
                          const std::vector<std::string>& manifest, SubmissionBuild& build) {
  std::error_code error;
  const auto size = fs::file_size(zip, error);
  if (error) return "unreadable zip (" + error.message() + ")";
  if (size > kMaxZip) return "the zip is " + mebibytes(size) + "; at most 64 MiB is accepted";
  const fs::path dir = work_dir / "intake";
  fs::create_directories(dir / "files");
  fs::copy_file(zip, dir / "submission.zip", fs::copy_options::overwrite_existing);
  std::vector<std::string> names;
  std::string prefix;
  if (auto failure = list_zip(dir, names); !failure.empty()) return failure;
  if (auto failure = zip_prefix(names, manifest, prefix); !failure.empty()) return failure;
  std::vector<std::string> wanted;
  for (const auto& name : manifest) {
    const auto entry = prefix + name;
    // unzip reads its arguments as patterns; a name with pattern characters is not taken.
    if (entry.find_first_of("*?[]\\") == std::string::npos &&
        std::find(names.begin(), names.end(), entry) != names.end()) {
      wanted.push_back(entry);
    }
  }
  if (!wanted.empty()) {
    std::vector<std::string> args = {"-qq", "-o", "submission.zip"};
    args.insert(args.end(), wanted.begin(), wanted.end());
    args.insert(args.end(), {"-d", "files"});
    const auto outcome = run_unzip(dir, args, kMaxSubmittedFile + 1);
    // The file-size limit stops unzip by SIGXFSZ, or it reports "disk full" (code 50).
    if (outcome.signal == SIGXFSZ || outcome.exit_code == 50) {
      return "a student file in the zip is larger than 1 MiB, the most a submitted file may be";
    }
    if (outcome.exit_code != 0 && outcome.exit_code != 1) {
      return "unreadable zip (" + first_lines(outcome.output, 1) + outcome.describe() + ")";
    }
  }
  for (const auto& name : manifest) {
    if (auto failure = take_one(dir / "files" / prefix, name, build_dir, build); !failure.empty()) {
      return failure;
    }
  }
  for (const auto& entry : names) {
    const bool taken =
        std::find(build.taken_files.begin(), build.taken_files.end(),
                  entry.substr(std::min(prefix.size(), entry.size()))) != build.taken_files.end() &&
        entry.rfind(prefix, 0) == 0;
    if (!taken && entry.back() != '/') build.ignored_files.push_back(entry);
  }
  return "";
}

bool is_zip(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[0] == 'P' && magic[1] == 'K' && (magic[2] == 3 || magic[2] == 5);
}

}  // namespace

std::string take_files(const fs::path& submission, const fs::path& work_dir,
                       const fs::path& build_dir, const std::vector<std::string>& manifest,
                       SubmissionBuild& build) {
  std::error_code error;
  std::string failure;
  if (fs::is_directory(submission, error)) {
    failure = take_from_folder(submission, build_dir, manifest, build);
  } else if (fs::is_regular_file(submission, error) && is_zip(submission)) {
    failure = take_from_zip(submission, work_dir, build_dir, manifest, build);
  } else {
    return submission.string() + " is neither a folder nor a zip";
  }
  if (failure.empty() && build.taken_files.empty()) {
    std::string expected;
    for (const auto& name : manifest) expected += (expected.empty() ? "" : ", ") + name;
    failure = "no student file in the submission (expected " + expected + ")";
  }
  return failure;
}

}  // namespace dgp::grader::detail
