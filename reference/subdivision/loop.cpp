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

// Every new position, from the old mesh alone [O(V + E)].
Targets loop_targets(Mesh& mesh, const LoopOptions& options) {
  Targets targets{std::vector<glm::dvec3>(mesh.vertex_slots()),
                  std::vector<glm::dvec3>(mesh.edge_slots())};
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), t = h.twin();
    const glm::dvec3 ends = h.vertex().position() + t.vertex().position();
    targets.edge[e.index()] =
        e.is_boundary() ? 0.5 * ends
                        : 0.375 * ends + 0.125 * (h.next().tip().position() +
                                                  t.next().tip().position());
  }
  for (Vertex v : mesh.vertices()) {
    glm::dvec3& target = targets.vertex[v.index()];
    if (v.is_boundary()) {
      target = options.fixed_boundary ? v.position() : subdivision::boundary_vertex_rule(v);
      continue;
    }
    glm::dvec3 sum(0.0);
    int n = 0;
    for (Vertex w : v.neighbors()) sum += w.position(), ++n;
    const double u = neighbour_weight(n, options.weights);
    target = (1.0 - n * u) * v.position() + u * sum;
  }
  return targets;
}

// One level: split every original edge, flip every new edge joining an old and a new
// vertex, then move every vertex to its target.
void loop_level(Ops& ops, const LoopOptions& options) {
  Mesh& mesh = ops.mesh();
  const Index old_vertices = Index(mesh.vertex_slots()), old_edges = Index(mesh.edge_slots());
  const Targets targets = loop_targets(mesh, options);
  mesh.reserve(old_vertices + old_edges, 2 * std::size_t(old_edges) + 3 * mesh.face_slots(),
               4 * mesh.face_slots());

  ops.phase("split edges");
  // For each new vertex (index old_vertices + k): the ends of the edge it split, and its
  // target. A split adds exactly one vertex, so new vertices are numbered in split order.
  struct Inserted {
    Index a, b;
    glm::dvec3 target;
  };
  std::vector<Inserted> inserted;
  inserted.reserve(old_edges);
  for (Index i = 0; i < old_edges; ++i) {
    if (mesh.is_erased(ElementKind::Edge, i)) continue;
    const Edge e = mesh.edge(i);
    const Index a = e.v0().index(), b = e.v1().index();
    const auto m = ops.split(e);
    if (!m || m->index() != old_vertices + inserted.size())
      throw Error("loop_subdivide: split_edge(" + to_string(e) +
                  (m ? ") did not append one vertex" : ") refused an edge of a triangle mesh"));
    inserted.push_back({a, b, targets.edge[i]});
  }

  ops.phase("flip new edges");
  // Every edge from a new vertex to an old one that is not a half of the split edge. Flips
  // add no edge and keep each edge's index, so one pass visits each edge once.
  const Index all_edges = Index(mesh.edge_slots());
  for (Index i = 0; i < all_edges; ++i) {
    if (mesh.is_erased(ElementKind::Edge, i)) continue;
    const Edge e = mesh.edge(i);
    Index m = e.v0().index(), o = e.v1().index();
    if ((m >= old_vertices) == (o >= old_vertices)) continue;  // old-old or new-new
    if (m < old_vertices) std::swap(m, o);
    const Inserted& split = inserted[m - old_vertices];
    if (o == split.a || o == split.b) continue;
    if (!ops.flip(e))
      throw Error("loop_subdivide: flip_edge(" + to_string(e) + ") refused a new edge");
  }

  ops.phase("new positions");
  for (Index i = 0; i < old_vertices; ++i)
    if (!mesh.is_erased(ElementKind::Vertex, i)) ops.move(mesh.vertex(i), targets.vertex[i]);
  for (std::size_t k = 0; k < inserted.size(); ++k)
    ops.move(mesh.vertex(old_vertices + Index(k)), inserted[k].target);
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
