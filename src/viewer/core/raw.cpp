#include "viewer/core/raw.h"

#include <glm/geometric.hpp>

namespace dgp::viewer {

bool live_halfedge(const Mesh& mesh, Index h) {
  return h < mesh.halfedge_slots() && mesh.halfedge_record(h).vertex < mesh.vertex_slots();
}

bool face_cycle(const Mesh& mesh, Index f, std::vector<Index>& out) {
  out.clear();
  if (f >= mesh.face_slots() || mesh.is_erased(ElementKind::Face, f)) return false;
  const Index start = mesh.face_halfedge(f);
  Index h = start;
  while (out.size() < kMaxWalk) {
    if (!live_halfedge(mesh, h)) return false;
    out.push_back(h);
    h = mesh.halfedge_record(h).next;
    if (h == start) return out.size() >= 3;
  }
  return false;
}

bool vertex_fan(const Mesh& mesh, Index v, std::vector<Index>& out) {
  out.clear();
  if (v >= mesh.vertex_slots() || mesh.is_erased(ElementKind::Vertex, v)) return false;
  const Index start = mesh.vertex_halfedge(v);
  Index h = start;
  while (out.size() < kMaxWalk) {
    if (!live_halfedge(mesh, h) || mesh.halfedge_record(h).vertex != v) return false;
    out.push_back(h);
    h = mesh.halfedge_record(h ^ 1u).next;  // twin().next(): the next outgoing halfedge
    if (h == start) return true;
  }
  return false;
}

int vertex_valence(const Mesh& mesh, Index v) {
  thread_local std::vector<Index> fan;
  return vertex_fan(mesh, v, fan) ? int(fan.size()) : 0;
}

glm::dvec3 face_area_normal(const Mesh& mesh, Index f) {
  thread_local std::vector<Index> cycle;
  if (!face_cycle(mesh, f, cycle)) return glm::dvec3(0.0);
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const glm::dvec3& p = mesh.vertex_position(mesh.halfedge_record(cycle[i]).vertex);
    const glm::dvec3& q =
        mesh.vertex_position(mesh.halfedge_record(cycle[(i + 1) % cycle.size()]).vertex);
    n += glm::cross(p, q);
  }
  return n;
}

glm::dvec3 vertex_normal(const Mesh& mesh, Index v) {
  std::vector<Index> fan;
  if (!vertex_fan(mesh, v, fan)) return glm::dvec3(0.0);
  glm::dvec3 n(0.0);
  for (Index h : fan) {
    const Index f = mesh.halfedge_record(h).face;
    if (f < mesh.face_slots()) n += face_area_normal(mesh, f);
  }
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0);
}

Index halfedge_tip(const Mesh& mesh, Index h) {
  if (h >= mesh.halfedge_slots()) return kNoIndex;
  return mesh.halfedge_record(h ^ 1u).vertex;
}

}  // namespace dgp::viewer
