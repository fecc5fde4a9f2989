// Assignment A2: subdivision surfaces. Read handouts/A2-subdivision.md first; the full
// contracts are in src/assignment/subdivision.h. Change the mesh only through `ops`
// (ops.split, ops.flip, ops.move, ...), so the viewer can step through your scheme.
#include "assignment/ops.h"
#include "assignment/track.h"

namespace dgp::student {

// Turns every face into quads: face points at centroids, edge midpoints, old vertices
// unchanged. The framework's ops.insert_vertex and ops.quadrangulate do the cutting (§5).
void linear_subdivide([[maybe_unused]] Ops& ops,
                      [[maybe_unused]] const LinearSubdivisionOptions& options) {
  throw NotImplemented("linear_subdivide", "A2 §2");
}

// Catmull-Clark: linear subdivision's connectivity, with face, edge and vertex points
// placed by the rules of §3 (boundary: 1/8, 3/4, 1/8).
void catmull_clark_subdivide([[maybe_unused]] Ops& ops,
                             [[maybe_unused]] const CatmullClarkOptions& options) {
  throw NotImplemented("catmull_clark_subdivide", "A2 §3");
}

// Loop: split every edge, flip each new edge joining an old and a new vertex, then move
// every vertex by the weights of §4. Refuses a mesh that is not all triangles.
void loop_subdivide([[maybe_unused]] Ops& ops, [[maybe_unused]] const LoopOptions& options) {
  throw NotImplemented("loop_subdivide", "A2 §4");
}

}  // namespace dgp::student
