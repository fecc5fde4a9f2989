#pragma once
// The few highlighted elements drawn over the mesh each frame (selection, the current
// step's focus, an invariant's culprits), as small vertex lists in the GeometryCache
// formats, drawn unlit in their exact colours.

#include <vector>

#include "journal/journal.h"
#include "viewer/core/geometry_cache.h"

namespace dgp::viewer {

struct Highlights {
  std::vector<SurfaceVertex> triangles;  // faces
  std::vector<LineVertex> lines;         // edges and halfedge arrows
  std::vector<PointVertex> points;       // vertices
};

// Adds ref drawn in `color`; elements that no longer exist are skipped [O(degree)].
void add_highlight(const Mesh& mesh, const ElementRef& ref, const Rgba& color, Highlights& out);

}  // namespace dgp::viewer
