// Reference linear subdivision (handout A2 §2).
#include "common.h"

namespace dgp::reference {

void linear_subdivide(Ops& ops, const LinearSubdivisionOptions& options) {
  subdivision::require_in_range(options, "linear_subdivide");
  subdivision::require_subdividable(ops.mesh(), "linear_subdivide", false);
  // insert_vertex places the edge points at midpoints and quadrangulate the face points at
  // centroids; old vertices stay: no position step.
  for (int level = 1; level <= options.levels; ++level) {
    ops.iteration(level);
    subdivision::quad_split(ops);
  }
}

}  // namespace dgp::reference
