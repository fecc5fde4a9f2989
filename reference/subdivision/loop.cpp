// Reference Loop subdivision (handout A2 §4), built from splits and flips as in the notes.
#include <cmath>
#include <numbers>

#include "common.h"
#include "mesh/big_array.h"

namespace dgp::reference {
namespace {

// The weight u of each neighbour of an interior vertex of valence n.
double neighbour_weight(int n, LoopWeights weights) {
  if (weights == LoopWeights::warren) return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n);
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  return (5.0 / 8.0 - c * c) / n;
}

// Written in full before they are read (erased slots never are), in 2 MB pages: filling
// and faulting in fresh 4 KB pages was a tenth of a level's time on a large mesh.
using Positions = dgp::detail::UnsetArray<glm::dvec3>;
Positions unset_positions(std::size_t n) {
  Positions positions;
  dgp::detail::reserve_huge(positions, n);
  positions.resize(n);
  return positions;
}

struct Targets {
  Positions vertex;  // by old vertex index
  Positions edge;    // by old edge index
};

// Every new position, from the old mesh alone [O(V + E)].
Targets loop_targets(Mesh& mesh, const LoopOptions& options) {
  Targets targets{unset_positions(mesh.vertex_slots()), unset_positions(mesh.edge_slots())};
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), t = h.twin();
    const glm::dvec3 ends = h.vertex().position() + t.vertex().position();
    targets.edge[e.index()] =
        e.is_boundary()
            ? 0.5 * ends
            : 0.375 * ends + 0.125 * (h.next().tip().position() + t.next().tip().position());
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
  // A split adds exactly one vertex, so the new vertices are numbered in split order. The
  // edges to flip are the cut edges from a new vertex to an old corner (not the two halves
  // of the split edge); they are found around each new vertex as it is made, in the order
  // they were created, which is also their index order. Splits never change their ends.
  std::vector<Index> to_flip;
  to_flip.reserve(mesh.face_slots());
  Index next_vertex = old_vertices;
  for (Index i = 0; i < old_edges; ++i) {
    if (mesh.is_erased(ElementKind::Edge, i)) continue;
    const Edge e = mesh.edge(i);
    const Vertex a = e.v0(), b = e.v1();
    const auto m = ops.split(e);
    if (!m || m->index() != next_vertex++)
      throw Error("loop_subdivide: split_edge(" + to_string(e) +
                  (m ? ") did not append one vertex" : ") refused an edge of a triangle mesh"));
    for (Halfedge h : m->outgoing())
      if (const Vertex o = h.tip(); o.index() < old_vertices && o != a && o != b)
        to_flip.push_back(h.edge().index());
  }

  ops.phase("flip new edges");
  for (const Index i : to_flip)
    if (!ops.flip(mesh.edge(i)))
      throw Error("loop_subdivide: flip_edge(" + to_string(mesh.edge(i)) + ") refused a new edge");

  ops.phase("new positions");
  for (Index i = 0; i < old_vertices; ++i)
    if (!mesh.is_erased(ElementKind::Vertex, i)) ops.move(mesh.vertex(i), targets.vertex[i]);
  Index new_vertex = old_vertices;  // the edges' points, in split order
  for (Index i = 0; i < old_edges; ++i)
    if (!mesh.is_erased(ElementKind::Edge, i)) ops.move(mesh.vertex(new_vertex++), targets.edge[i]);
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
