#pragma once
// Helpers both releases share (student*.cpp, autograder*.cpp); not part of dgp_release's
// interface.

#include <filesystem>
#include <string>

namespace dgp::release::detail {

// The bytes of `path`. \throw Error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& path);
// Writes `text` to `path` (replacing it). \throw Error naming it when it cannot be written.
void write_file(const std::filesystem::path& path, const std::string& text);

// Both releases are made from the last commit of the instructor's `tree` (a git work tree),
// so that the student tree and the autograder agree with each other and with the history.
// Writes that commit's files into the existing folder `into`. \throw Error when git fails.
void export_last_commit(const std::filesystem::path& tree, const std::filesystem::path& into);

// The uncommitted changes to tree/reference/ (staged, unstaged or untracked files, as
// `git status --porcelain` lines joined by "; "), "" when there are none: those edits would
// not be in a release made from the last commit. \throw InvalidInput when `tree` is not a
// git work tree.
std::string uncommitted_reference_changes(const std::filesystem::path& tree);

// A release meets uncommitted changes to reference/: without `force` refuses (InvalidInput,
// exit 2, its message after `where`: "dgp release autograder: "); with it, returns the
// warning to print (the release goes on, from the last commit). "" when reference/ is clean.
std::string check_reference_committed(const std::filesystem::path& tree, const std::string& where,
                                      bool force);

}  // namespace dgp::release::detail
