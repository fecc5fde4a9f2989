#pragma once
// Shared by the A6 reference files: input checks and a face's corners.
#include <array>
#include <cmath>
#include <initializer_list>
#include <string>

#include <glm/vec3.hpp>

#include "mesh/errors.h"
#include "mesh/mesh.h"

namespace dgp::reference::a6 {

inline bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// \throw InvalidInput naming `function` unless every point is finite.
inline void require_finite(const char* function, std::initializer_list<glm::dvec3> points) {
  for (const glm::dvec3& p : points)
    if (!is_finite(p)) throw InvalidInput(std::string(function) + ": a coordinate is not finite");
}

// \throw InvalidInput unless the mesh has faces, all of them triangles.
inline void require_triangle_mesh(const char* function, const Mesh& mesh) {
  if (mesh.n_faces() == 0) throw InvalidInput(std::string(function) + ": the mesh has no faces");
  for (Face f : mesh.faces())
    if (!f.is_triangle())
      throw InvalidInput(std::string(function) + ": " + to_string(f) + " is not a triangle");
}

inline std::array<glm::dvec3, 3> corners(Face f) {
  const Halfedge h = f.halfedge();
  return {h.vertex().position(), h.tip().position(), h.next().tip().position()};
}

}  // namespace dgp::reference::a6
