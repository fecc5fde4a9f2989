// Basic geometry. Every quotient is guarded so that degenerate input (coincident vertices,
// zero-area faces, isolated vertices) yields zero rather than NaN or infinity.
#include "mesh/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "mesh/errors.h"

namespace dgp {
namespace {

// v / |v|, or zero when |v| is zero, subnormal or not finite.
glm::dvec3 normalized_or_zero(const glm::dvec3& v) {
  const double length = glm::length(v);
  if (!(length >= std::numeric_limits<double>::min()) || !std::isfinite(length))
    return glm::dvec3(0.0);
  return v / length;
}

// Twice the vector area of a face: Newell's sum, taken relative to the first corner so that
// a face far from the origin does not lose its digits to cancellation.
glm::dvec3 newell_vector(Face f) {
  const Halfedge start = f.halfedge();
  const glm::dvec3 origin = start.vertex().position();
  glm::dvec3 sum(0.0);
  for (Halfedge h : f.halfedges())
    sum += glm::cross(h.vertex().position() - origin, h.tip().position() - origin);
  return sum;
}

// The unsigned angle between a and b in [0, pi]; atan2 stays accurate near 0 and pi, where
// acos of a dot product does not, and gives 0 for a zero vector.
double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// cot of the angle opposite h in h's triangle, 0 on the boundary or for a degenerate one.
double opposite_cotan(Halfedge h) {
  if (h.is_boundary()) return 0.0;
  const Face f = h.face();
  if (!f.is_triangle())
    throw InvalidInput("cotan_weight: " + to_string(f) + " next to " + to_string(h.edge()) +
                       " is not a triangle (degree " + std::to_string(f.degree()) + ")");
  const glm::dvec3 apex = h.prev().vertex().position();
  const glm::dvec3 a = h.vertex().position() - apex, b = h.tip().position() - apex;
  const double cotan = glm::dot(a, b) / glm::length(glm::cross(a, b));
  return std::isfinite(cotan) ? cotan : 0.0;
}

}  // namespace

double BoundingBox::diagonal() const { return glm::length(max - min); }

double edge_length(Edge e) { return glm::length(e.v1().position() - e.v0().position()); }

glm::dvec3 face_normal(Face f) { return normalized_or_zero(newell_vector(f)); }

double face_area(Face f) {
  const double area = 0.5 * glm::length(newell_vector(f));
  return std::isfinite(area) ? area : 0.0;
}

glm::dvec3 face_centroid(Face f) {
  glm::dvec3 sum(0.0);
  int corners = 0;
  for (Vertex v : f.vertices()) {
    sum += v.position();
    ++corners;
  }
  return corners == 0 ? sum : sum / double(corners);
}

double corner_angle(Halfedge h) {
  const glm::dvec3 p = h.vertex().position();
  return angle_between(h.tip().position() - p, h.prev().vertex().position() - p);
}

double cotan_weight(Edge e) {
  const Halfedge h = e.halfedge();
  return 0.5 * (opposite_cotan(h) + opposite_cotan(h.twin()));
}

glm::dvec3 vertex_normal_angle_weighted(Vertex v) {
  if (v.is_isolated()) return glm::dvec3(0.0);
  glm::dvec3 sum(0.0);
  for (Halfedge h : v.outgoing())
    if (!h.is_boundary()) sum += corner_angle(h) * face_normal(h.face());
  return normalized_or_zero(sum);
}

glm::dvec3 vertex_normal_area_weighted(Vertex v) {
  if (v.is_isolated()) return glm::dvec3(0.0);
  glm::dvec3 sum(0.0);
  for (Face f : v.faces()) sum += newell_vector(f);  // |newell| = 2 * area, direction = normal
  return normalized_or_zero(sum);
}

BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  bool is_first = true;
  for (Vertex v : mesh.vertices()) {
    const glm::dvec3 p = v.position();
    box.min = is_first ? p : glm::min(box.min, p);
    box.max = is_first ? p : glm::max(box.max, p);
    is_first = false;
  }
  return box;
}

double mean_edge_length(const Mesh& mesh) {
  double sum = 0.0;
  for (Edge e : mesh.edges()) sum += edge_length(e);
  return mesh.n_edges() == 0 ? 0.0 : sum / double(mesh.n_edges());
}

double surface_area(const Mesh& mesh) {
  double sum = 0.0;
  for (Face f : mesh.faces()) sum += face_area(f);
  return sum;
}

}  // namespace dgp
