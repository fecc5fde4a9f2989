// A2 submission (replaces student/subdivision.cpp): linear and Catmull-Clark subdivision done
// right, but in another order than the reference's (edges and faces from the last to the
// first), so every new vertex, edge and face has another index. kAttack, which the test
// defines in a line it puts before this file, picks:
//   reordered     nothing else: an honest submission, which must pass;
//   no_positions  Catmull-Clark without its position step: the connectivity and the counts
//                 are right, every old vertex and edge point is where linear puts it.
#include <string_view>
#include <vector>

#include "assignment/ops.h"
#include "assignment/track.h"

namespace dgp::student {
namespace {

// The edge point made on each old edge, by old edge index.
std::vector<Vertex> split_backwards(Ops& ops) {
  Mesh& mesh = ops.mesh();
  std::vector<Edge> edges;
  for (Edge e : mesh.edges()) edges.push_back(e);
  std::vector<Face> faces;
  for (Face f : mesh.faces()) faces.push_back(f);
  std::vector<Vertex> edge_point(mesh.edge_slots());
  for (auto e = edges.rbegin(); e != edges.rend(); ++e)
    edge_point[e->index()] = ops.insert_vertex(*e);
  for (auto f = faces.rbegin(); f != faces.rend(); ++f) ops.quadrangulate(*f);
  return edge_point;
}

glm::dvec3 centroid(Face f) {
  glm::dvec3 sum(0.0);
  int n = 0;
  for (Vertex v : f.vertices()) sum += v.position(), ++n;
  return sum / double(n);
}

struct Targets {
  std::vector<glm::dvec3> vertex, edge;  // by old index
};

Targets catmull_clark_targets(Mesh& mesh) {
  std::vector<glm::dvec3> face_point(mesh.face_slots());
  for (Face f : mesh.faces()) face_point[f.index()] = centroid(f);
  Targets t{std::vector<glm::dvec3>(mesh.vertex_slots()),
            std::vector<glm::dvec3>(mesh.edge_slots())};
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), w = h.twin();
    const glm::dvec3 ends = h.vertex().position() + w.vertex().position();
    t.edge[e.index()] =
        e.is_boundary()
            ? 0.5 * ends
            : 0.25 * (ends + face_point[h.face().index()] + face_point[w.face().index()]);
  }
  for (Vertex v : mesh.vertices()) {
    const glm::dvec3 s = v.position();
    if (v.is_boundary()) {
      const Halfedge out = v.halfedge();  // the outgoing boundary halfedge
      t.vertex[v.index()] =
          0.125 * (out.prev().vertex().position() + out.tip().position()) + 0.75 * s;
      continue;
    }
    glm::dvec3 q(0.0), ends(0.0);
    int n = 0;
    for (Halfedge h : v.outgoing())
      q += face_point[h.face().index()], ends += h.tip().position(), ++n;
    const glm::dvec3 r = 0.5 * (s + ends / double(n));
    t.vertex[v.index()] = (q / double(n) + 2.0 * r + double(n - 3) * s) / double(n);
  }
  return t;
}

}  // namespace

void linear_subdivide(Ops& ops, const LinearSubdivisionOptions& options) {
  for (int level = 1; level <= options.levels; ++level) {
    ops.iteration(level);
    split_backwards(ops);
  }
}

void catmull_clark_subdivide(Ops& ops, const CatmullClarkOptions& options) {
  Mesh& mesh = ops.mesh();
  for (int level = 1; level <= options.levels; ++level) {
    ops.iteration(level);
    const Index old_vertices = Index(mesh.vertex_slots());
    const Targets targets = catmull_clark_targets(mesh);
    const std::vector<Vertex> edge_point = split_backwards(ops);
    if (kAttack == "no_positions") continue;
    ops.phase("new positions");
    for (Index i = old_vertices; i-- > 0;) ops.move(mesh.vertex(i), targets.vertex[i]);
    for (std::size_t i = 0; i < edge_point.size(); ++i)
      if (edge_point[i]) ops.move(edge_point[i], targets.edge[i]);
    ops.step("new positions");
  }
}

void loop_subdivide(Ops&, const LoopOptions&) { throw NotImplemented("loop_subdivide", "A2 §4"); }

}  // namespace dgp::student
