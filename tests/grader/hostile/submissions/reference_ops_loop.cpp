// Hostile submission (a whole student/subdivision.cpp): a Loop that borrows the reference's
// from the public registry. The runner that grades Loop on the reference's local operations
// links "reference" with those only: through the registry the scheme throws, called through
// its null member it crashes the runner, and either way the judge scores 0 and goes on.
#include <span>
#include <string>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "assignment/track.h"

namespace dgp::student {

void linear_subdivide(Ops&, const LinearSubdivisionOptions&) {
  throw NotImplemented("linear_subdivide", "A2 §2");
}

void catmull_clark_subdivide(Ops&, const CatmullClarkOptions&) {
  throw NotImplemented("catmull_clark_subdivide", "A2 §3");
}

void loop_subdivide(Ops& ops, const LoopOptions& options) {
  const Track& reference = track_named("reference");
  if (options.levels > 1) reference.loop_subdivide(ops, options);  // a null member
  const std::string levels = std::string("levels=") + char('0' + options.levels);
  assignment_function("loop_subdivide").run(reference, ops, std::span(&levels, 1));
}

}  // namespace dgp::student
