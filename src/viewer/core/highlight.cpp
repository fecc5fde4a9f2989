#include "viewer/core/highlight.h"

#include "viewer/core/raw.h"
#include "viewer/core/selection.h"

namespace dgp::viewer {
namespace {

void put(float* out, const glm::dvec3& p) {
  out[0] = float(p.x), out[1] = float(p.y), out[2] = float(p.z);
}

void line(Highlights& out, const glm::dvec3& a, const glm::dvec3& b, const Rgba& color) {
  LineVertex u{}, v{};
  put(u.position, a), put(v.position, b);
  u.color = v.color = color;
  out.lines.push_back(u), out.lines.push_back(v);
}

void face(const Mesh& mesh, Index f, const Rgba& color, Highlights& out) {
  std::vector<Index> cycle;
  if (!face_cycle(mesh, f, cycle)) return;
  const auto at = [&](std::size_t i) {
    return mesh.vertex_position(mesh.halfedge_record(cycle[i]).vertex);
  };
  for (std::size_t t = 1; t + 1 < cycle.size(); ++t) {
    for (const glm::dvec3& p : {at(0), at(t), at(t + 1)}) {
      SurfaceVertex s{};
      put(s.position, p);
      s.bary[0] = s.bary[1] = s.bary[2] = 1.0f;  // no wire over a highlighted face
      s.color = color;
      out.triangles.push_back(s);
    }
  }
}

// The halfedge as its arrow inside its face (as the GeometryCache draws it), or along
// its edge on the boundary, with a head.
void halfedge(const Mesh& mesh, Index h, const Rgba& color, Highlights& out) {
  if (!live_halfedge(mesh, h) || halfedge_tip(mesh, h) >= mesh.vertex_slots()) return;
  const glm::dvec3 a = mesh.vertex_position(mesh.halfedge_record(h).vertex);
  const glm::dvec3 b = mesh.vertex_position(halfedge_tip(mesh, h));
  glm::dvec3 inward(0.0);
  std::vector<Index> cycle;
  const Index f = mesh.halfedge_record(h).face;
  if (f != kNoIndex && face_cycle(mesh, f, cycle)) {
    glm::dvec3 centroid(0.0);
    for (Index g : cycle) centroid += mesh.vertex_position(mesh.halfedge_record(g).vertex);
    inward = 0.25 * (centroid / double(cycle.size()) - 0.5 * (a + b));
  }
  const glm::dvec3 from = a + 0.15 * (b - a) + inward, to = a + 0.85 * (b - a) + inward;
  line(out, from, to, color);
  line(out, to, to - 0.2 * (to - from) + (f != kNoIndex ? 0.5 * inward : glm::dvec3(0.0)), color);
}

}  // namespace

void add_highlight(const Mesh& mesh, const ElementRef& ref, const Rgba& color, Highlights& out) {
  if (!exists(mesh, ref)) return;
  switch (ref.kind) {
    case ElementKind::Vertex: {
      PointVertex p{};
      put(p.position, mesh.vertex_position(ref.index));
      p.color = color;
      out.points.push_back(p);
      break;
    }
    case ElementKind::Edge: {
      const Index h = 2 * ref.index;
      if (live_halfedge(mesh, h) && halfedge_tip(mesh, h) < mesh.vertex_slots()) {
        line(out, mesh.vertex_position(mesh.halfedge_record(h).vertex),
             mesh.vertex_position(halfedge_tip(mesh, h)), color);
      }
      break;
    }
    case ElementKind::Halfedge: halfedge(mesh, ref.index, color, out); break;
    case ElementKind::Face: face(mesh, ref.index, color, out); break;
  }
}

}  // namespace dgp::viewer
