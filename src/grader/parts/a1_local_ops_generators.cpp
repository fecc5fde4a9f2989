// Part A1's operation choosers and seeded random operation sequences (a1_local_ops_generators.h).

#include "grader/parts/a1_local_ops_generators.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "assignment/ops.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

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
