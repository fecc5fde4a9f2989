#pragma once
// Part A1's shorthands for catalog entries (a1_local_ops_catalog.cpp,
// reference/grading/a1_local_ops_hidden.cpp).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "grader/catalog_helpers.h"
#include "grader/parts/a1_local_ops.h"
#include "grader/parts/a1_local_ops_generators.h"

namespace dgp::grader::entries {

using OperationMaker =
    std::function<std::vector<OperationSpec>(const Mesh& input, std::uint64_t seed)>;

// `test`, whose one operation is chosen on its input, run on 2M side-by-side copies of the
// input in one task: in copy r every interior vertex and every face next to the operated
// element (or, for a face operation, its edge neighbours) stores its (r mod M)-th halfedge
// that touches the element, and copies M..2M-1 run the operated edge (or the face's edges)
// the other way. So an "if (v.halfedge() == h)" a student forgot costs points
// (catalog_rounds.cpp). \throw InvalidInput when the test has not exactly one operation.
TestCase with_handle_rounds(TestCase test);

// A test of one fixed operation, chosen on the input by `choose`, in handle-choice rounds.
inline TestCase single(std::string id, std::string assignment, std::string title, LocalOp op,
                       TestKind kind, double points, MeshMaker mesh,
                       std::function<OperationSpec(const Mesh&, std::uint64_t)> choose) {
  LocalOpsSpec spec;
  spec.op = op;
  spec.make_operations = [choose = std::move(choose)](const Mesh& input, std::uint64_t seed) {
    return std::vector<OperationSpec>{choose(input, seed)};
  };
  TestCase test = local_ops_test(std::move(spec));
  test.id = std::move(id);
  test.assignment = std::move(assignment);
  test.title = std::move(title);
  test.kind = kind;
  test.points = points;
  test.make_mesh = std::move(mesh);
  return with_handle_rounds(std::move(test));
}

// A seeded random sequence of `count` operations drawn from `mix`.
inline TestCase sequence(std::string id, std::string assignment, std::string title, LocalOp op,
                         double points, MeshMaker mesh, std::vector<std::pair<LocalOp, double>> mix,
                         std::size_t count) {
  LocalOpsSpec spec;
  spec.op = op;
  spec.random = {std::move(mix), count};
  TestCase test = local_ops_test(std::move(spec));
  test.id = std::move(id);
  test.assignment = std::move(assignment);
  test.title = std::move(title);
  test.kind = TestKind::Random;
  test.points = points;
  test.make_mesh = std::move(mesh);
  return test;
}

// `op` on an edge accepted by `accept`, picked by the seed.
inline auto on_edge(LocalOp op, std::function<bool(Edge)> accept) {
  return [op, accept = std::move(accept)](const Mesh& mesh, std::uint64_t seed) {
    return edge_operation(op, mesh, seed, accept);
  };
}

// `op` on a face reached through a halfedge accepted by `accept`.
inline auto on_face(LocalOp op, std::function<bool(Halfedge)> accept) {
  return [op, accept = std::move(accept)](const Mesh& mesh, std::uint64_t seed) {
    return face_operation(op, mesh, seed, accept);
  };
}

inline bool any_edge(Edge) { return true; }
inline bool any_halfedge(Halfedge) { return true; }

}  // namespace dgp::grader::entries
