#include "local_ops_data.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "datasets.h"
#include "mesh/errors.h"

namespace dgp::bench {

PolygonSoup jittered_quad_grid_soup(int n, std::uint64_t seed) {
  PolygonSoup soup;
  const auto side = static_cast<std::size_t>(n) + 1;
  soup.positions = jittered_grid_positions(n, seed);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const auto a = Index(y * side + x), b = a + 1, c = Index(a + side), d = c + 1;
      soup.add_face({a, b, d, c});
    }
  }
  return soup;
}

namespace {

// The vertices reached first by a breadth-first walk from `start`, at most `limit` of them.
std::vector<Index> breadth_first(const Mesh& mesh, Vertex start, std::size_t limit) {
  std::vector<char> seen(mesh.vertex_slots(), 0);
  std::vector<Index> order{start.index()};
  seen[start.index()] = 1;
  for (std::size_t i = 0; i < order.size() && order.size() < limit; ++i) {
    for (Vertex w : mesh.vertex(order[i]).neighbors()) {
      if (seen[w.index()] || order.size() >= limit) continue;
      seen[w.index()] = 1;
      order.push_back(w.index());
    }
  }
  return order;
}

// The live vertex nearest the centre of the bounding box: the same place on every grid.
Vertex central_vertex(const Mesh& mesh) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (Vertex v : mesh.vertices()) lo = glm::min(lo, v.position()), hi = glm::max(hi, v.position());
  const glm::dvec3 centre = 0.5 * (lo + hi);
  Vertex best = *mesh.vertices().begin();
  double best_d = 1e300;
  for (Vertex v : mesh.vertices()) {
    const glm::dvec3 d = v.position() - centre;
    if (glm::dot(d, d) < best_d) best_d = glm::dot(d, d), best = v;
  }
  return best;
}

bool ring_free(Vertex v, const std::vector<char>& blocked) {
  if (blocked[v.index()] || v.is_boundary()) return false;
  for (Vertex w : v.neighbors())
    if (blocked[w.index()]) return false;
  return true;
}

void block_ring(Vertex v, std::vector<char>& blocked) {
  blocked[v.index()] = 1;
  for (Vertex w : v.neighbors()) blocked[w.index()] = 1;
}

}  // namespace

std::vector<VertexPair> pick_edges(const Mesh& mesh, std::size_t count, std::size_t region,
                                   std::uint64_t seed, bool patch) {
  std::mt19937_64 rng(seed);
  std::vector<Index> candidates;
  if (patch) {
    candidates = breadth_first(mesh, central_vertex(mesh), mesh.vertex_slots());
  } else if (region > 0) {
    std::uniform_int_distribution<Index> any(0, Index(mesh.vertex_slots() - 1));
    candidates = breadth_first(mesh, mesh.vertex(any(rng)), region);
  } else {
    candidates.resize(mesh.vertex_slots());
    std::iota(candidates.begin(), candidates.end(), Index(0));
  }
  if (!patch) std::shuffle(candidates.begin(), candidates.end(), rng);
  std::vector<char> blocked(mesh.vertex_slots(), 0);
  std::vector<VertexPair> picked;
  for (Index i : candidates) {
    if (picked.size() >= count) break;
    const Vertex a = mesh.vertex(i);
    if (a.is_erased() || a.is_isolated() || !ring_free(a, blocked)) continue;
    std::vector<Halfedge> out;
    for (Halfedge h : a.outgoing()) out.push_back(h);
    const Halfedge h = out[std::uniform_int_distribution<std::size_t>(0, out.size() - 1)(rng)];
    if (h.edge().is_boundary() || !ring_free(h.tip(), blocked)) continue;
    const Halfedge even = h.edge().halfedge();  // a = e.v0(), b = e.v1()
    picked.push_back({even.vertex().index(), even.tip().index()});
    block_ring(a, blocked);
    block_ring(h.tip(), blocked);
  }
  return picked;
}

std::vector<Index> resolve_edges(const Mesh& mesh, const std::vector<VertexPair>& pairs) {
  std::vector<Index> edges;
  edges.reserve(pairs.size());
  for (const VertexPair& p : pairs) {
    Index found = kNoIndex;
    for (Halfedge h : mesh.vertex(p.a).outgoing())
      if (h.tip().index() == p.b) found = h.edge().index();
    if (found == kNoIndex)
      throw InvalidInput("resolve_edges: no edge v" + std::to_string(p.a) + "-v" +
                         std::to_string(p.b));
    edges.push_back(found);
  }
  return edges;
}

std::vector<Index> pick_faces(const Mesh& mesh, std::size_t count, std::size_t region,
                              std::uint64_t seed, bool patch) {
  std::mt19937_64 rng(seed);
  std::vector<Index> faces;
  if (patch || region > 0) {
    std::uniform_int_distribution<Index> any(0, Index(mesh.vertex_slots() - 1));
    const Vertex start = patch ? central_vertex(mesh) : mesh.vertex(any(rng));
    std::vector<char> seen(mesh.face_slots(), 0);
    for (Index v : breadth_first(mesh, start, patch ? count : region))
      for (Face f : mesh.vertex(v).faces())
        if (!seen[f.index()]) seen[f.index()] = 1, faces.push_back(f.index());
  } else {
    for (Face f : mesh.faces()) faces.push_back(f.index());
  }
  if (!patch) std::shuffle(faces.begin(), faces.end(), rng);
  if (faces.size() > count) faces.resize(count);
  return faces;
}

}  // namespace dgp::bench
