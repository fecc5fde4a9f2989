#include "release/internal.h"

#include <fstream>
#include <iterator>

#include "mesh/errors.h"
#include "release/student_process.h"

namespace dgp::release::detail {
namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error("cannot write " + path.string());
}

void export_last_commit(const fs::path& tree, const fs::path& into) {
  const ProcessResult exported = run_process(
      {"sh", "-c", "git archive --format=tar HEAD | tar -x -C \"$0\"", into.string()}, tree);
  if (exported.exit_code != 0) throw Error("cannot export the last commit: " + exported.output);
}

std::string uncommitted_reference_changes(const fs::path& tree) {
  const ProcessResult status = run_process(
      {"git", "status", "--porcelain", "--untracked-files=all", "--", "reference"}, tree);
  if (status.exit_code != 0) {
    throw InvalidInput(tree.string() + " is not a git work tree (git status: " + status.output +
                       "): a release is made from its last commit");
  }
  std::string changes;
  std::size_t begin = 0;
  while (begin < status.output.size()) {
    std::size_t end = status.output.find('\n', begin);
    if (end == std::string::npos) end = status.output.size();
    if (end > begin)
      changes += (changes.empty() ? "" : "; ") + status.output.substr(begin, end - begin);
    begin = end + 1;
  }
  return changes;
}

std::string check_reference_committed(const fs::path& tree, const std::string& where, bool force) {
  const std::string changes = uncommitted_reference_changes(tree);
  if (changes.empty()) return "";
  const std::string what = "reference/ has uncommitted changes (" + changes +
                           "): the release is made from the last commit, without them";
  if (!force) {
    throw InvalidInput(where + what +
                       ". Commit or stash them, or --force to release the last commit anyway");
  }
  return "warning: " + what + " (--force)";
}

}  // namespace dgp::release::detail
