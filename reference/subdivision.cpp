// Placeholder until the reference schemes land (issue 12, A2).
#include "assignment/ops.h"
#include "assignment/track.h"

namespace dgp::reference {

void linear_subdivide(Ops&, const LinearSubdivisionOptions&) {
  throw NotImplemented("linear_subdivide", "A2 §2");
}
void catmull_clark_subdivide(Ops&, const CatmullClarkOptions&) {
  throw NotImplemented("catmull_clark_subdivide", "A2 §3");
}
void loop_subdivide(Ops&, const LoopOptions&) { throw NotImplemented("loop_subdivide", "A2 §4"); }

}  // namespace dgp::reference
