#pragma once
// Basic geometry on a mesh: normals, areas, angles, cotan weights, lengths, bounds.
// Degenerate input (zero-length normal, zero area) returns zero vectors, never NaN.

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp {

struct BoundingBox {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  double diagonal() const;
};

// Per element, O(degree) each.
double edge_length(Edge e);
glm::dvec3 face_normal(Face f);    // unit (Newell's method for polygons), zero if degenerate
double face_area(Face f);          // polygon area (Newell), exact for planar faces
glm::dvec3 face_centroid(Face f);  // the average of the face's corners
// Angle at h.vertex() between h and h.prev().twin() in h.face(), unsigned in [0, pi] (a
// reflex polygon corner gets its complement to 2 pi); on a boundary halfedge, the same
// angle between the two boundary edges.
double corner_angle(Halfedge h);
// (cot alpha + cot beta) / 2, boundary side counts 0, a zero-area triangle's side counts 0.
// \throw InvalidInput if a face next to e is not a triangle.
double cotan_weight(Edge e);
glm::dvec3 vertex_normal_angle_weighted(Vertex v);  // unit; zero if isolated or degenerate
glm::dvec3 vertex_normal_area_weighted(Vertex v);   // unit, weighted by face area; zero likewise
// Whole mesh, O(V), O(E) or O(F); an empty mesh gives a zero box, 0 and 0.
BoundingBox bounding_box(const Mesh& mesh);
double mean_edge_length(const Mesh& mesh);
double surface_area(const Mesh& mesh);

}  // namespace dgp
