// The judge's registry of parts, from DGP_GRADER_PARTS.

#include <array>
#include <string>

#include "grader/part.h"
#include "grader/parts/parts.h"
#include "mesh/errors.h"

namespace dgp::grader {

std::span<const PartGrader* const> part_graders() {
#define DGP_PART_GRADER(P) &P##_grader(),
  static const std::array graders = {DGP_GRADER_PARTS(DGP_PART_GRADER)};
#undef DGP_PART_GRADER
  return graders;
}

const PartGrader& part_grader(std::string_view name) {
  std::string known;
  for (const PartGrader* grader : part_graders()) {
    if (grader->name() == name) return *grader;
    known += (known.empty() ? "" : ", ") + std::string(grader->name());
  }
  throw InvalidInput("unknown grader part '" + std::string(name.substr(0, 40)) +
                     "' (known: " + known + ")");
}

}  // namespace dgp::grader
