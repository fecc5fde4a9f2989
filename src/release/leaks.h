#pragma once
// The student release's leak checks: nothing of reference/ (its files, its function
// bodies, its symbols in built objects) and no hidden test's id may reach the tree.
// Each finding names the file it is in, relative to the folder checked.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dgp::release {

struct Leak {
  std::string file;  // relative to the checked folder: "student/local_ops.cpp"
  std::string what;  // "holds the body of flip_edge (reference/local_ops/flip.cpp)"
};
std::string to_string(const Leak& leak);  // "FILE: WHAT"

// C-like tokens of `text`: identifiers and numbers, string literals, single punctuation
// characters. `cpp`: comments are dropped (only in C++ files: a glob such as
// student/*.cpp in a Markdown file is not a comment) [O(size)].
std::vector<std::string> code_tokens(std::string_view text, bool cpp);

// A function body of reference/, normalised (tokens joined by one space), from '{' to '}'.
struct ReferenceBody {
  std::string file;      // "reference/local_ops/flip.cpp"
  std::string function;  // "flip_edge"
  std::string text;
  std::size_t tokens = 0;
};
// Every outermost function body of at least `min_tokens` tokens in the C++ files of
// tree/reference/ [O(size)].
std::vector<ReferenceBody> reference_bodies(const std::filesystem::path& tree,
                                            std::size_t min_tokens = 40);

// Files of `release` that are reference/'s: any path under reference/, or a file whose
// bytes equal one of instructor_tree/reference/ under another name.
std::vector<Leak> find_reference_files(const std::filesystem::path& release,
                                       const std::filesystem::path& instructor_tree);
// Text files of `release` holding one of `bodies` (normalised compare) [O(files x bodies)].
std::vector<Leak> find_reference_bodies(const std::filesystem::path& release,
                                        const std::vector<ReferenceBody>& bodies);
// Text files of `release` naming one of `ids` as a whole id (not "A1.flip.random" inside
// "A1.flip.random_icosphere").
std::vector<Leak> find_test_ids(const std::filesystem::path& release,
                                const std::vector<std::string>& ids);
// Relocatable objects (*.o) under `build_dir` that define or use a dgp::reference::
// symbol; an object that cannot be read is reported too (the check could not be made).
std::vector<Leak> find_reference_symbols(const std::filesystem::path& build_dir);

// The regular files under `root`, relative and sorted, without .git/ and build/ at the top.
std::vector<std::filesystem::path> release_files(const std::filesystem::path& root);

}  // namespace dgp::release
