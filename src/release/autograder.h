#pragma once
// `dgp release autograder --out FILE.zip`: the Gradescope bundle (setup.sh, run_autograder,
// the hidden tests and their visibility settings), written from the last commit of the
// instructor's tree (as the student release is).

#include <filesystem>
#include <iosfwd>

namespace dgp::release {

struct AutograderOptions {
  std::filesystem::path out;   // the bundle, FILE.zip
  bool force = false;          // replace an existing FILE.zip; release despite uncommitted
                               // changes to reference/ (warned)
  std::filesystem::path tree;  // the git work tree to bundle; empty: the one dgp was built from
};

// Writes the bundle from the last commit of options.tree and prints what it did (and a
// warning, if any) on `log`. \throw InvalidInput for bad options or uncommitted changes to
// reference/ without --force (exit 2), Error when a step fails.
void write_autograder_bundle(const AutograderOptions& options, std::ostream& log);

}  // namespace dgp::release
