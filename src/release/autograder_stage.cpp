// Staging the bundle: the instructor's tree as needed to build the judge, and the
// Gradescope scripts at the top where Gradescope looks for them.
#include <fstream>
#include <string>
#include <system_error>

#include "mesh/errors.h"
#include "release/autograder_internal.h"

namespace dgp::release::detail {
namespace {

namespace fs = std::filesystem;

// The templates copied to the bundle's top (src/release/gradescope/), and their modes.
struct Template {
  const char* name;
  fs::perms mode;
};
constexpr fs::perms kExecutable = fs::perms(0755);
constexpr fs::perms kReadable = fs::perms(0644);
constexpr Template kTemplates[] = {{"setup.sh", kExecutable},
                                   {"run_autograder", kExecutable},
                                   {"finish_results.cmake", kReadable},
                                   {"autograder.conf", kReadable},
                                   {"README.md", kReadable}};

// Dot-files (.git, editor state), build trees and replay folders are not the tree's.
bool is_skipped(const fs::path& name) {
  const std::string text = name.string();
  return text.empty() || text[0] == '.' || text == "build" || text == "dgp-replay";
}

void copy_file(const fs::path& from, const fs::path& to, fs::perms mode) {
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::permissions(to, mode);
}

// The mode a bundled file keeps: executable when its owner may run it (./lab), else 0644.
fs::perms bundled_mode(const fs::path& file) {
  const auto perms = fs::status(file).permissions();
  return (perms & fs::perms::owner_exec) != fs::perms::none ? kExecutable : kReadable;
}

void copy_folder(const fs::path& from, const fs::path& to) {
  for (auto it = fs::recursive_directory_iterator(from); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path name = it->path().filename();
    if (is_skipped(name) || it->is_symlink()) {
      if (it->is_directory() && !it->is_symlink()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) {
      copy_file(it->path(), to / fs::relative(it->path(), from), bundled_mode(it->path()));
    }
  }
}

}  // namespace

void stage_bundle(const fs::path& source, const fs::path& staging,
                  const std::vector<std::string>& manifest) {
  for (const std::string& file : kBundledFiles) {
    if (!fs::is_regular_file(source / file)) {
      throw Error("dgp release autograder: " + (source / file).string() + " is missing");
    }
    copy_file(source / file, staging / file, bundled_mode(source / file));
  }
  for (const std::string& folder : kBundledFolders) {
    if (!fs::is_directory(source / folder)) {
      throw Error("dgp release autograder: " + (source / folder).string() + " is missing");
    }
    copy_folder(source / folder, staging / folder);
  }
  const fs::path templates = source / "src" / "release" / "gradescope";
  for (const Template& file : kTemplates) {
    copy_file(templates / file.name, staging / file.name, file.mode);
  }
  std::ofstream list(staging / "manifest.txt");
  for (const std::string& name : manifest) list << name << '\n';
  if (!list.flush()) {
    throw IOError((staging / "manifest.txt").string(), "", "cannot write the manifest");
  }
}

}  // namespace dgp::release::detail
