#pragma once
// `dgp release autograder --out FILE.zip`: the Gradescope bundle (setup.sh, run_autograder,
// the hidden tests and their visibility settings), written from the instructor's tree.

#include <filesystem>

namespace dgp::release {

struct AutograderOptions {
  std::filesystem::path out;  // the bundle, FILE.zip
  bool force = false;         // replace an existing FILE.zip
};

// Writes the bundle. \throw InvalidInput for bad options (exit 2), Error when a step fails.
void write_autograder_bundle(const AutograderOptions& options);

}  // namespace dgp::release
