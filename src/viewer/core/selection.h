#pragma once
// The selected element, picking it with a ray, walking it with keys, and the inspector's
// text. Everything reads raw records, so it works on a broken mesh.

#include <optional>
#include <string>

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "viewer/core/camera.h"

namespace dgp::viewer {

using Selection = std::optional<ElementRef>;

// Where a pick ray hits: the face, the point, and the element under it (a vertex near a
// corner, an edge on a face's border, the face's own halfedge a little inside the border,
// where halfedge arrows are drawn, otherwise the face).
struct Pick {
  ElementRef element;
  Index face = kNoIndex;
  glm::dvec3 point{0.0};
  double distance = 0.0;  // along the ray
};
// The nearest face the ray hits (faces fan-triangulated) [O(F)]; nullopt on a miss.
std::optional<Pick> pick(const Mesh& mesh, const Ray& ray);

enum class Walk { Next, Prev, Twin, Vertex, Tip, Edge, Face, Halfedge };
const char* walk_name(Walk walk);  // "next", "prev", "twin", ...
// The element reached from `from` by `walk`: next/prev/twin/vertex/tip/edge/face of a
// halfedge, or the halfedge of a vertex, edge or face. nullopt with `why` set when the walk
// does not apply (a boundary halfedge's face) or the record is unset or out of range.
Selection walk(const Mesh& mesh, const ElementRef& from, Walk walk, std::string* why = nullptr);

// True when ref names an existing, not erased slot of the mesh [O(1)].
bool exists(const Mesh& mesh, const ElementRef& ref);
// The inspector's text: the element's name and describe()'s neighbourhood.
std::string inspect(const Mesh& mesh, const ElementRef& ref);

}  // namespace dgp::viewer
