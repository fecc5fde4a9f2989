#include "viewer/core/selection.h"

#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh/validate.h"
#include "viewer/core/raw.h"

namespace dgp::viewer {
namespace {

// Moller-Trumbore; the distance along the ray, or a negative number on a miss.
double intersect(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return -1.0;
  const glm::dvec3 s = ray.origin - a;
  const double u = glm::dot(s, p) / det;
  if (u < 0.0 || u > 1.0) return -1.0;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) / det;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  return glm::dot(e2, q) / det;
}

double segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? glm::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Which element of the hit face lies under the point; the bands are fractions of the
// face's mean edge length, wide enough to hit with a mouse.
ElementRef classify(const Mesh& mesh, Index f, const glm::dvec3& p,
                    const std::vector<Index>& cycle) {
  double mean = 0.0;
  for (Index h : cycle) {
    mean += glm::length(mesh.vertex_position(halfedge_tip(mesh, h)) -
                        mesh.vertex_position(mesh.halfedge_record(h).vertex));
  }
  mean /= double(cycle.size());
  double best_corner = std::numeric_limits<double>::max(), best_side = best_corner;
  Index corner = kNoIndex, side = kNoIndex;
  for (Index h : cycle) {
    const glm::dvec3& a = mesh.vertex_position(mesh.halfedge_record(h).vertex);
    const glm::dvec3& b = mesh.vertex_position(halfedge_tip(mesh, h));
    if (double d = glm::length(p - a); d < best_corner) best_corner = d, corner = h;
    if (double d = segment_distance(p, a, b); d < best_side) best_side = d, side = h;
  }
  if (best_corner < 0.15 * mean) return {ElementKind::Vertex, mesh.halfedge_record(corner).vertex};
  if (best_side < 0.05 * mean) return {ElementKind::Edge, side / 2};
  if (best_side < 0.2 * mean) return {ElementKind::Halfedge, side};
  return {ElementKind::Face, f};
}

}  // namespace

std::optional<Pick> pick(const Mesh& mesh, const Ray& ray) {
  std::optional<Pick> best;
  std::vector<Index> cycle;
  for (Index f = 0; f < mesh.face_slots(); ++f) {
    if (!face_cycle(mesh, f, cycle)) continue;
    const glm::dvec3& a = mesh.vertex_position(mesh.halfedge_record(cycle[0]).vertex);
    for (std::size_t i = 1; i + 1 < cycle.size(); ++i) {
      const double t =
          intersect(ray, a, mesh.vertex_position(mesh.halfedge_record(cycle[i]).vertex),
                    mesh.vertex_position(mesh.halfedge_record(cycle[i + 1]).vertex));
      if (t > 0.0 && (!best || t < best->distance)) {
        best = Pick{{ElementKind::Face, f}, f, ray.origin + t * ray.direction, t};
      }
    }
  }
  if (best) {
    face_cycle(mesh, best->face, cycle);
    best->element = classify(mesh, best->face, best->point, cycle);
  }
  return best;
}

const char* walk_name(Walk walk) {
  static const char* const names[] = {"next", "prev", "twin", "vertex",
                                      "tip",  "edge", "face", "halfedge"};
  return names[int(walk)];
}

bool exists(const Mesh& mesh, const ElementRef& ref) {
  return ref.index < mesh.slots(ref.kind) && !mesh.is_erased(ref.kind, ref.index);
}

namespace {
Selection checked(const Mesh& mesh, ElementRef ref, std::string* why, const char* what) {
  if (exists(mesh, ref)) return ref;
  if (why) *why = std::string(what) + " is unset, out of range or erased";
  return std::nullopt;
}

Selection walk_halfedge(const Mesh& mesh, Index h, Walk walk, std::string* why) {
  const HalfedgeRecord& r = mesh.halfedge_record(h);
  switch (walk) {
    case Walk::Next: return checked(mesh, {ElementKind::Halfedge, r.next}, why, "next");
    case Walk::Prev: return checked(mesh, {ElementKind::Halfedge, r.prev}, why, "prev");
    case Walk::Twin: return ElementRef{ElementKind::Halfedge, h ^ 1u};
    case Walk::Vertex: return checked(mesh, {ElementKind::Vertex, r.vertex}, why, "origin");
    case Walk::Tip: return checked(mesh, {ElementKind::Vertex, halfedge_tip(mesh, h)}, why, "tip");
    case Walk::Edge: return ElementRef{ElementKind::Edge, h / 2};
    case Walk::Face:
      if (r.face == kNoIndex) {
        if (why)
          *why = element_name(ElementKind::Halfedge, h) + " is a boundary halfedge (no face)";
        return std::nullopt;
      }
      return checked(mesh, {ElementKind::Face, r.face}, why, "face");
    case Walk::Halfedge: return ElementRef{ElementKind::Halfedge, h};
  }
  return std::nullopt;
}
}  // namespace

Selection walk(const Mesh& mesh, const ElementRef& from, Walk walk, std::string* why) {
  if (!exists(mesh, from)) {
    if (why) *why = element_name(from.kind, from.index) + " no longer exists";
    return std::nullopt;
  }
  Index h = kNoIndex;
  switch (from.kind) {
    case ElementKind::Halfedge: return walk_halfedge(mesh, from.index, walk, why);
    case ElementKind::Vertex: h = mesh.vertex_halfedge(from.index); break;
    case ElementKind::Edge: h = 2 * from.index; break;
    case ElementKind::Face: h = mesh.face_halfedge(from.index); break;
  }
  const Selection start = checked(mesh, {ElementKind::Halfedge, h}, why, "its halfedge");
  if (!start || walk == Walk::Halfedge) return start;
  // From a vertex, edge or face, every other walk goes through its halfedge first.
  return walk_halfedge(mesh, h, walk, why);
}

std::string inspect(const Mesh& mesh, const ElementRef& ref) {
  if (ref.index >= mesh.slots(ref.kind)) {
    return element_name(ref.kind, ref.index) + ": out of range (the mesh has " +
           std::to_string(mesh.slots(ref.kind)) + " slots)";
  }
  return describe(mesh, ref.kind, ref.index);
}

}  // namespace dgp::viewer
