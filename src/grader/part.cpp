// The runner's registry of parts, from DGP_GRADER_PARTS.

#include "grader/part.h"

#include <array>
#include <string>

#include "grader/parts/parts.h"
#include "mesh/errors.h"

namespace dgp::grader {

std::span<const PartRunner> part_runners() {
#define DGP_PART_RUNNER(P) P##_runner(),
  static const std::array runners = {DGP_GRADER_PARTS(DGP_PART_RUNNER)};
#undef DGP_PART_RUNNER
  return runners;
}

const PartRunner& part_runner(std::string_view name) {
  std::string known;
  for (const PartRunner& runner : part_runners()) {
    if (runner.part == name) return runner;
    known += (known.empty() ? "" : ", ") + std::string(runner.part);
  }
  throw InvalidInput("unknown grader part '" + std::string(name.substr(0, 40)) +
                     "' (known: " + known + ")");
}

}  // namespace dgp::grader
