// Reference Loop subdivision (handout A2 §4), built from splits and flips as in the notes.
#include <cmath>
#include <numbers>

#include "common.h"

namespace dgp::reference {
namespace {

// The weight u of each neighbour of an interior vertex of valence n.
double neighbour_weight(int n, LoopWeights weights) {
  if (weights == LoopWeights::warren) return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n);
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  return (5.0 / 8.0 - c * c) / n;
}

struct Targets {
  std::vector<glm::dvec3> vertex;  // by old vertex index
  std::vector<glm::dvec3> edge;    // by old edge index
};

// Every new position, from the old mesh alone. One pass over the edges gives the edge
// points and each vertex's neighbour sum and valence, then one over the vertices [O(V + E)].
Targets loop_targets(Mesh& mesh, const LoopOptions& options) {
  const std::size_t vertices = mesh.vertex_slots();
  Targets targets{std::vector<glm::dvec3>(vertices, glm::dvec3(0.0)),
                  std::vector<glm::dvec3>(mesh.edge_slots())};
  std::vector<int> valence(vertices, 0);
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), t = h.twin();
    const Index a = h.vertex().index(), b = t.vertex().index();
    const glm::dvec3 pa = mesh.vertex_position(a), pb = mesh.vertex_position(b);
    targets.vertex[a] += pb, targets.vertex[b] += pa;  // neighbour sums for now
    ++valence[a], ++valence[b];
    targets.edge[e.index()] =
        e.is_boundary()
            ? 0.5 * (pa + pb)
            : 0.375 * (pa + pb) + 0.125 * (h.next().tip().position() + t.next().tip().position());
  }
  for (Vertex v : mesh.vertices()) {
    glm::dvec3& target = targets.vertex[v.index()];
    if (v.is_boundary()) {
      target = options.fixed_boundary ? v.position() : subdivision::boundary_vertex_rule(v);
      continue;
    }
    const int n = valence[v.index()];
    const double u = neighbour_weight(n, options.weights);
    target = (1.0 - n * u) * v.position() + u * target;
  }
  return targets;
}

// One level: split every original edge, flip every new edge joining an old and a new
// vertex, then move every vertex to its target.
void loop_level(Ops& ops, const LoopOptions& options) {
  Mesh& mesh = ops.mesh();
  const Index old_vertices = Index(mesh.vertex_slots()), old_edges = Index(mesh.edge_slots());
  const std::size_t old_faces = mesh.face_slots();
  const Targets targets = loop_targets(mesh, options);
  mesh.reserve(old_vertices + old_edges, 2 * std::size_t(old_edges) + 3 * old_faces, 4 * old_faces);

  ops.phase("split edges");
  // The new edges to flip, found as each split makes them: from the new vertex m to an old
  // vertex other than the two ends of the split edge. Later splits leave them alone.
  std::vector<Edge> to_flip;
  to_flip.reserve(3 * old_faces);
  std::vector<glm::dvec3> edge_point;  // of new vertex old_vertices + k
  edge_point.reserve(old_edges);
  for (Index i = 0; i < old_edges; ++i) {
    if (mesh.is_erased(ElementKind::Edge, i)) continue;
    const Edge e = mesh.edge(i);
    const Vertex a = e.v0(), b = e.v1();
    const auto m = ops.split(e);
    if (!m || m->index() != old_vertices + edge_point.size())
      throw Error("loop_subdivide: split_edge(" + to_string(e) +
                  (m ? ") did not append one vertex" : ") refused an edge of a triangle mesh"));
    edge_point.push_back(targets.edge[i]);
    for (Halfedge h : m->outgoing()) {
      const Vertex w = h.tip();
      if (w.index() < old_vertices && w != a && w != b) to_flip.push_back(h.edge());
    }
  }

  ops.phase("flip new edges");
  for (Edge e : to_flip)
    if (!ops.flip(e))
      throw Error("loop_subdivide: flip_edge(" + to_string(e) + ") refused a new edge");

  ops.phase("new positions");
  for (Index i = 0; i < old_vertices; ++i)
    if (!mesh.is_erased(ElementKind::Vertex, i)) ops.move(mesh.vertex(i), targets.vertex[i]);
  for (std::size_t k = 0; k < edge_point.size(); ++k)
    ops.move(mesh.vertex(old_vertices + Index(k)), edge_point[k]);
  ops.step("new positions");
}

}  // namespace

void loop_subdivide(Ops& ops, const LoopOptions& options) {
  subdivision::require_in_range(options, "loop_subdivide");
  subdivision::require_subdividable(ops.mesh(), "loop_subdivide", true);
  for (int level = 1; level <= options.levels; ++level) {
    ops.iteration(level);
    loop_level(ops, options);
  }
}

}  // namespace dgp::reference
