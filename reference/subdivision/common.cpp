// Helpers shared by the reference subdivision schemes (handout A2).
#include "common.h"

namespace dgp::reference::subdivision {

void require_subdividable(const Mesh& mesh, const char* function, bool triangles_only) {
  const std::string name(function);
  if (mesh.n_faces() == 0)
    throw InvalidInput(name + ": the mesh is empty (" + std::to_string(mesh.n_vertices()) +
                       " vertices, no faces)");
  for (Vertex v : mesh.vertices())
    if (v.is_isolated())
      throw InvalidInput(name + ": " + to_string(v) + " is isolated (no edge); remove it first");
  if (!triangles_only) return;
  for (Face f : mesh.faces())
    if (!f.is_triangle())
      throw InvalidInput(name + ": " + to_string(f) + " has " + std::to_string(f.degree()) +
                         " corners; Loop subdivision takes triangle meshes only");
  for (Edge e : mesh.edges()) {
    const Halfedge h = e.halfedge(), t = h.twin();
    if (!e.is_boundary() && h.next().tip() == t.next().tip())
      throw InvalidInput(name + ": " + to_string(h.face()) + " and " + to_string(t.face()) +
                         " are a pillow (two triangles on the same three vertices)");
  }
}

glm::dvec3 boundary_vertex_rule(Vertex v) {
  const Halfedge out = v.halfedge();  // v's outgoing boundary halfedge
  return 0.75 * v.position() + 0.125 * (out.tip().position() + out.prev().vertex().position());
}

glm::dvec3 centroid(Face f) {
  glm::dvec3 sum(0.0);
  int n = 0;
  for (Vertex v : f.vertices()) sum += v.position(), ++n;
  return sum / double(n);
}

std::vector<Vertex> quad_split(Ops& ops) {
  Mesh& mesh = ops.mesh();
  const Index edges = Index(mesh.edge_slots()), faces = Index(mesh.face_slots());
  std::size_t corners = 0;  // sum of face degrees: the new edges from the face points
  for (Face f : mesh.faces()) corners += std::size_t(f.degree());
  // Each level's arrays grow once: V + E + F vertices, 2E + corners edges, corners faces.
  mesh.reserve(mesh.vertex_slots() + edges + faces, 2 * std::size_t(edges) + corners, corners);

  ops.phase("insert edge points");
  std::vector<Vertex> edge_point(edges);
  for (Index i = 0; i < edges; ++i)
    if (!mesh.is_erased(ElementKind::Edge, i)) edge_point[i] = ops.insert_vertex(mesh.edge(i));
  ops.phase("quadrangulate faces");
  for (Index i = 0; i < faces; ++i)
    if (!mesh.is_erased(ElementKind::Face, i)) ops.quadrangulate(mesh.face(i));
  return edge_point;
}

}  // namespace dgp::reference::subdivision
