#pragma once
// The Gradescope bundle's steps (autograder*.cpp); not part of dgp_release's interface.

#include <filesystem>
#include <string>
#include <vector>

namespace dgp::release::detail {

// What the bundle holds of the instructor's tree: the files and folders needed to build
// the judge and the runner (reference/ and its hidden tests included). Tests, handouts and
// benchmarks are not built there.
inline const std::vector<std::string> kBundledFiles = {"CMakeLists.txt", "CMakePresets.json",
                                                       "lab"};
inline const std::vector<std::string> kBundledFolders = {"src", "student", "reference", "scenes"};

// Copies `source`'s bundled files and folders into `staging` (without dot-files, build
// folders or symbolic links), then the Gradescope templates of src/release/gradescope/
// to its top, and writes the submission manifest (manifest.txt, one path a line).
// \throw Error naming a missing part of the tree.
void stage_bundle(const std::filesystem::path& source, const std::filesystem::path& staging,
                  const std::vector<std::string>& manifest);

// Zips the contents of `folder` into `zip` (which must not exist) with the zip program,
// keeping the files' modes. \throw Error when zip is missing or fails.
void zip_folder(const std::filesystem::path& folder, const std::filesystem::path& zip);

}  // namespace dgp::release::detail
