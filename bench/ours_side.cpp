#include "ours_side.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace dgp::bench {

std::size_t traverse(const Mesh& mesh) {
  std::size_t sum = 0;
  for (Vertex v : mesh.vertices())
    for (Halfedge h : v.outgoing()) sum += h.tip().index();
  for (Face f : mesh.faces())
    for (Vertex v : f.vertices()) sum += v.index();
  return sum;
}

namespace {

bool has_boundary_neighbour(Vertex v) {
  for (Vertex w : v.neighbors())
    if (w.is_boundary()) return true;
  return false;
}

// Marks every vertex within two edges of v.
void block_two_ring(Vertex v, std::vector<char>& blocked) {
  blocked[v.index()] = 1;
  for (Vertex w : v.neighbors()) {
    blocked[w.index()] = 1;
    for (Vertex u : w.neighbors()) blocked[u.index()] = 1;
  }
}

}  // namespace

std::vector<Index> pick_deletions(const Mesh& mesh, double face_fraction, std::uint64_t seed) {
  std::vector<Index> order(mesh.vertex_slots());
  std::iota(order.begin(), order.end(), Index(0));
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  std::vector<char> blocked(mesh.vertex_slots(), 0);
  const auto target = static_cast<std::size_t>(face_fraction * double(mesh.n_faces()));
  std::vector<Index> picked;
  std::size_t faces = 0;
  for (Index i : order) {
    if (faces >= target) break;
    const Vertex v = mesh.vertex(i);
    if (blocked[i] || v.is_erased() || v.is_isolated() || v.is_boundary() ||
        has_boundary_neighbour(v))
      continue;
    picked.push_back(i);
    faces += std::size_t(v.degree());
    block_two_ring(v, blocked);
  }
  return picked;
}

namespace {

// The link of v becomes a boundary loop: each outer halfedge (opposite v in an incident
// face) loses its face and is linked to the outer halfedge of the next face around v.
void delete_vertex(Mesh& mesh, Vertex v) {
  std::vector<Halfedge> spokes, outer, after;
  for (Halfedge h : v.outgoing()) {
    spokes.push_back(h);
    outer.push_back(h.next());
    after.push_back(h.next().next().twin().next());
  }
  for (std::size_t i = 0; i < outer.size(); ++i) {
    outer[i].set_face(Face());
    outer[i].set_next(after[i]);
    outer[i].vertex().set_halfedge(outer[i]);  // a boundary vertex stores its boundary halfedge
  }
  for (Halfedge h : spokes) {
    mesh.erase(h.face());
    mesh.erase(h.edge());
  }
  mesh.erase(v);
}

}  // namespace

void delete_vertices(Mesh& mesh, const std::vector<Index>& vertices) {
  for (Index v : vertices) delete_vertex(mesh, mesh.vertex(v));
}

std::size_t formula_bytes(const Mesh& mesh) {
  return sizeof(HalfedgeRecord) * mesh.halfedge_slots() +
         (sizeof(Index) + sizeof(glm::dvec3)) * mesh.vertex_slots() +
         sizeof(Index) * mesh.face_slots();
}

}  // namespace dgp::bench
