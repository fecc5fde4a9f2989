#include "grader/generators.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "assignment/ops.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "mesh/builder.h"
#include "mesh/io.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"

namespace dgp::grader {
namespace {

Mesh from_soup(std::vector<glm::dvec3> positions, std::initializer_list<std::vector<Index>> faces) {
  PolygonSoup soup;
  soup.positions = std::move(positions);
  for (const std::vector<Index>& face : faces) soup.add_face(std::span(face.data(), face.size()));
  return mesh_from_soup(soup);
}

OperationSpec spec(LocalOp op, Halfedge h) {
  OperationSpec result;
  result.op = op;
  result.from = h.vertex().position();
  result.to = h.tip().position();
  if (op == local_op("extrude_face") && h.face()) result.offset = extrude_offset(h.face());
  return result;
}

template <class T>
const T& pick(const std::vector<T>& items, std::uint64_t seed, const char* what) {
  if (items.empty()) throw InvalidInput(std::string("generator: no ") + what + " fits the test");
  std::mt19937_64 random(seed);
  return items[random() % items.size()];
}

// Whether the endpoints of h are found again by position (positions are unique there).
bool addressable(const Mesh& mesh, Halfedge h) {
  return locate_vertex(mesh, h.vertex().position(), 1e-12) == h.vertex().index() &&
         locate_vertex(mesh, h.tip().position(), 1e-12) == h.tip().index();
}

LocalOp draw_op(const RandomSequence& sequence, std::mt19937_64& random) {
  double total = 0;
  for (const auto& [op, weight] : sequence.mix) total += weight;
  double x = std::uniform_real_distribution<double>(0, total)(random);
  for (const auto& [op, weight] : sequence.mix) {
    if (x < weight) return op;
    x -= weight;
  }
  return sequence.mix.back().first;
}

// A random halfedge for `op`: of a random live face for face operations, else the even
// halfedge of a random live edge. Null when the mesh has none that can be addressed.
Halfedge draw_target(Mesh& mesh, LocalOp op, std::mt19937_64& random) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    Halfedge h;
    if (takes_face(op)) {
      if (mesh.n_faces() == 0) return {};
      Index f = Index(random() % mesh.face_slots());
      while (mesh.face(f).is_erased()) f = Index((f + 1) % mesh.face_slots());
      h = mesh.face(f).halfedge();
    } else {
      if (mesh.n_edges() == 0) return {};
      Index e = Index(random() % mesh.edge_slots());
      while (mesh.edge(e).is_erased()) e = Index((e + 1) % mesh.edge_slots());
      h = mesh.edge(e).halfedge();
    }
    if (addressable(mesh, h)) return h;
  }
  return {};
}

}  // namespace

Mesh jittered(Mesh mesh, double fraction, std::uint64_t seed) {
  jitter(mesh, fraction, seed);
  return mesh;
}

Mesh scene(const std::string& name) {
  return canonical(read_mesh(std::string(DGP_SCENES_DIR) + "/" + name).mesh);
}

Mesh single_triangle() { return from_soup({{0, 0, 0}, {1, 0, 0}, {0.3, 0.9, 0}}, {{0, 1, 2}}); }

Mesh pillow() { return from_soup({{0, 0, 0}, {1, 0, 0}, {0.4, 0.8, 0.1}}, {{0, 1, 2}, {1, 0, 2}}); }

Mesh starred_icosahedron() {
  Mesh ico = icosphere(0);
  PolygonSoup soup = to_soup(ico);
  const std::vector<Index> split(soup.face(0).begin(), soup.face(0).end());
  const glm::dvec3 centre =
      (soup.positions[split[0]] + soup.positions[split[1]] + soup.positions[split[2]]) / 3.0;
  PolygonSoup starred;
  starred.positions = soup.positions;
  starred.positions.push_back(centre * 1.05);
  const Index d = Index(starred.positions.size() - 1);
  for (std::size_t f = 1; f < soup.n_faces(); ++f) starred.add_face(soup.face(f));
  for (int k = 0; k < 3; ++k) starred.add_face({split[k], split[(k + 1) % 3], d});
  return mesh_from_soup(starred);
}

Mesh quad_with_chord() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-0.2, 1.6, 0.3}},
                   {{0, 1, 2, 3}, {0, 3, 4}, {0, 4, 2}, {2, 4, 3}});
}

Mesh hexagon_fan() {
  std::vector<glm::dvec3> positions;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * 3.14159265358979 / 3;
    positions.push_back({std::cos(angle), std::sin(angle), 0.05 * k});
  }
  for (int k = 0; k < 6; ++k) {
    const double angle = (k + 0.5) * 3.14159265358979 / 3;
    positions.push_back({1.8 * std::cos(angle), 1.8 * std::sin(angle), 0});
  }
  PolygonSoup soup;
  soup.positions = positions;
  soup.add_face({0, 1, 2, 3, 4, 5});
  for (Index k = 0; k < 6; ++k) soup.add_face({(k + 1) % 6, k, Index(6 + k)});
  return mesh_from_soup(soup);
}

Mesh pentagon_and_ear() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1.3, 0.8, 0}, {0.5, 1.4, 0}, {-0.3, 0.8, 0.5}},
                   {{0, 1, 2, 3, 4}, {1, 0, 4}});
}

Mesh faces_sharing_a_corner() {
  // a b w r s p1 p2 p3 p4: the faces of ab, (a b r w s) and (b a p1 p2 w p3 p4), both hold w.
  return from_soup({{0, 0, 0},
                    {1, 0, 0},
                    {0.5, 1, 0},
                    {1, 0.6, 0.1},
                    {0, 0.6, 0.1},
                    {-0.5, -0.5, -0.3},
                    {-0.6, 1, -0.3},
                    {1.6, 1, -0.3},
                    {1.5, -0.5, -0.3}},
                   {{0, 1, 3, 2, 4}, {1, 0, 5, 6, 2, 7, 8}, {0, 4, 2, 6, 5}, {1, 8, 7, 2, 3}});
}

Mesh quad_grid_with_degree2_vertex() {
  PolygonSoup soup = to_soup(grid(3, 3, false));
  // The middle quad's first edge is interior; its midpoint joins both faces of that edge.
  const std::vector<Index> middle(soup.face(4).begin(), soup.face(4).end());
  const Index u = middle[0], v = middle[1];
  const Index m = Index(soup.positions.size());
  soup.positions.push_back(0.5 * (soup.positions[u] + soup.positions[v]));
  PolygonSoup cut;
  cut.positions = soup.positions;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    std::vector<Index> face;
    const auto corners = soup.face(f);
    for (std::size_t k = 0; k < corners.size(); ++k) {
      face.push_back(corners[k]);
      const Index next = corners[(k + 1) % corners.size()];
      if ((corners[k] == u && next == v) || (corners[k] == v && next == u)) face.push_back(m);
    }
    cut.add_face(std::span(face.data(), face.size()));
  }
  return mesh_from_soup(cut);
}

Mesh partly_triangulated_grid() {
  const PolygonSoup soup = to_soup(grid(4, 4, false));
  PolygonSoup cut;
  cut.positions = soup.positions;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const std::vector<Index> q(soup.face(f).begin(), soup.face(f).end());
    if (f % 2 == 0 && q.size() == 4) {
      cut.add_face({q[0], q[1], q[2]});
      cut.add_face({q[0], q[2], q[3]});
    } else {
      cut.add_face(std::span(q.data(), q.size()));
    }
  }
  return mesh_from_soup(cut);
}

Mesh cut_quad_pillow() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}},
                   {{0, 1, 2, 3}, {0, 3, 2}, {0, 2, 1}});
}

Mesh octahedron() {
  return from_soup(
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

Mesh triangle_inside_pentagon() {
  // a b x c d r: T (a b x), P (a x b c d), Q (b a r), and two faces closing the rest.
  return from_soup(
      {{0, 0, 0}, {1, 0, 0}, {0.5, 0.4, 0.3}, {1.2, 1, 0}, {-0.2, 1, 0}, {0.5, -0.8, -0.5}},
      {{0, 1, 2}, {0, 2, 1, 3, 4}, {1, 0, 5}, {1, 5, 4, 3}, {5, 0, 4}});
}

Mesh hexagon_with_outer_chord() {
  std::vector<glm::dvec3> positions;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * 3.14159265358979 / 3;
    positions.push_back({std::cos(angle), std::sin(angle), 0.3 * (k % 2)});
  }
  return from_soup(positions, {{0, 1, 2, 3, 4, 5}, {0, 5, 4, 3}, {3, 2, 1, 0}});
}

Mesh canonical(const Mesh& mesh) { return mesh_from_soup(to_soup(mesh)); }

OperationSpec edge_operation(LocalOp op, const Mesh& mesh, std::uint64_t seed,
                             const std::function<bool(Edge)>& accept) {
  std::vector<Edge> edges;
  for (Edge e : mesh.edges()) {
    if (accept(e)) edges.push_back(e);
  }
  return spec(op, pick(edges, seed, "edge").halfedge());
}

OperationSpec face_operation(LocalOp op, const Mesh& mesh, std::uint64_t seed,
                             const std::function<bool(Halfedge)>& accept) {
  std::vector<Halfedge> halfedges;
  for (Halfedge h : mesh.halfedges()) {
    if (!h.is_boundary() && accept(h)) halfedges.push_back(h);
  }
  return spec(op, pick(halfedges, seed, "face"));
}

OperationSpec operation_between(LocalOp op, const Mesh& mesh, Index a, Index b) {
  for (Halfedge h : mesh.vertex(a).outgoing()) {
    if (h.tip().index() == b) return spec(op, h);
  }
  throw InvalidInput("operation_between: no edge joins v" + std::to_string(a) + " and v" +
                     std::to_string(b));
}

bool is_interior_edge(Edge e) { return !e.v0().is_boundary() && !e.v1().is_boundary(); }
bool touches_boundary(Edge e) { return !e.is_boundary() && !is_interior_edge(e); }
bool is_boundary_edge(Edge e) { return e.is_boundary(); }

std::vector<OperationSpec> random_operations(const Mesh& input, const RandomSequence& sequence,
                                             std::uint64_t seed, const Track& track) {
  Mesh mesh = input;
  OpsOptions options;
  options.track = &track;
  Ops ops(mesh, options);
  std::mt19937_64 random(seed);
  std::vector<OperationSpec> operations;
  for (std::size_t k = 0; k < sequence.count; ++k) {
    const LocalOp op = draw_op(sequence, random);
    const Halfedge h = draw_target(mesh, op, random);
    if (!h) break;
    operations.push_back(spec(op, h));
    const Outcome outcome = run_operation(ops, mesh, operations.back(), 1e-12, k + 1);
    if (outcome.status != OutcomeStatus::Returned && outcome.status != OutcomeStatus::Refused)
      throw Error("random_operations: the " + std::string(track.name) +
                  " track failed: " + outcome.message);
  }
  return operations;
}

glm::dvec3 extrude_offset(Face f) {
  glm::dvec3 normal(0.0);
  double length = 0;
  int n = 0;
  for (Halfedge h : f.halfedges()) {
    const glm::dvec3 p = h.vertex().position(), q = h.tip().position();
    normal += glm::cross(p, q);
    length += glm::length(q - p);
    ++n;
  }
  if (glm::length(normal) == 0) return {0, 0, 0.1 * length / n};
  return glm::normalize(normal) * (0.1 * length / n);
}

}  // namespace dgp::grader
