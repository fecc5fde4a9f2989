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

double edge_length(Edge e);
glm::dvec3 face_normal(Face f);        // unit (Newell's method for polygons), zero if degenerate
double face_area(Face f);              // polygon area (Newell), exact for planar faces
glm::dvec3 face_centroid(Face f);
double corner_angle(Halfedge h);       // angle at h.vertex() between h and h.prev().twin() in h.face()
double cotan_weight(Edge e);           // (cot alpha + cot beta) / 2, boundary side counts 0; triangles
glm::dvec3 vertex_normal_angle_weighted(Vertex v);
glm::dvec3 vertex_normal_area_weighted(Vertex v);
BoundingBox bounding_box(const Mesh& mesh);
double mean_edge_length(const Mesh& mesh);
double surface_area(const Mesh& mesh);

}  // namespace dgp
