// Reference Catmull-Clark subdivision (handout A2 §3).
#include "common.h"

namespace dgp::reference {
namespace {

struct Targets {
  std::vector<glm::dvec3> vertex;  // by old vertex index
  std::vector<glm::dvec3> edge;    // by old edge index
};

// Every new position, from the old mesh alone [O(V + E + F)].
Targets catmull_clark_targets(Mesh& mesh) {
  std::vector<glm::dvec3> face_point(mesh.face_slots());
  for (Face f : mesh.faces()) face_point[f.index()] = subdivision::centroid(f);
  Targets targets{std::vector<glm::dvec3>(mesh.vertex_slots()),
                  std::vector<glm::dvec3>(mesh.edge_slots())};
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), t = h.twin();
    const glm::dvec3 ends = h.vertex().position() + t.vertex().position();
    targets.edge[e.index()] =
        e.is_boundary()
            ? 0.5 * ends
            : 0.25 * (ends + face_point[h.face().index()] + face_point[t.face().index()]);
  }
  for (Vertex v : mesh.vertices()) {
    if (v.is_boundary()) {
      targets.vertex[v.index()] = subdivision::boundary_vertex_rule(v);
      continue;
    }
    // Q: average of the face points around v; R: of the midpoints of v's edges; S: v.
    const glm::dvec3 s = v.position();
    glm::dvec3 faces(0.0), ends(0.0);
    int n = 0;
    for (Halfedge h : v.outgoing()) {
      faces += face_point[h.face().index()];
      ends += h.tip().position();
      ++n;
    }
    const glm::dvec3 q = faces / double(n), r = 0.5 * (s + ends / double(n));
    targets.vertex[v.index()] = (q + 2.0 * r + double(n - 3) * s) / double(n);
  }
  return targets;
}

}  // namespace

void catmull_clark_subdivide(Ops& ops, const CatmullClarkOptions& options) {
  subdivision::require_in_range(options, "catmull_clark_subdivide");
  Mesh& mesh = ops.mesh();
  subdivision::require_subdividable(mesh, "catmull_clark_subdivide", false);
  for (int level = 1; level <= options.levels; ++level) {
    ops.iteration(level);
    const Index old_vertices = Index(mesh.vertex_slots());
    const Targets targets = catmull_clark_targets(mesh);
    // The face points are the centroids, where quadrangulate puts them.
    const std::vector<Vertex> edge_point = subdivision::quad_split(ops);
    ops.phase("new positions");
    for (Index i = 0; i < old_vertices; ++i)
      if (!mesh.is_erased(ElementKind::Vertex, i)) ops.move(mesh.vertex(i), targets.vertex[i]);
    for (std::size_t i = 0; i < edge_point.size(); ++i)
      if (edge_point[i]) ops.move(edge_point[i], targets.edge[i]);
    ops.step("new positions");
  }
}

}  // namespace dgp::reference
