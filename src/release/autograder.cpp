// Placeholder until the Gradescope bundle's implementation lands in this file: the
// subcommand exists and refuses clearly instead of failing to link.
#include "release/autograder.h"

#include "mesh/errors.h"

namespace dgp::release {

void write_autograder_bundle(const AutograderOptions&) {
  throw InvalidInput("dgp release autograder: not available in this build");
}

}  // namespace dgp::release
