#pragma once
// Shorthands for defining catalog entries (parts/*_catalog.cpp, reference/grading/*.cpp).

#include <string>
#include <utility>

#include "grader/catalog.h"
#include "grader/generators.h"
#include "grader/parts/a1_local_ops.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/parts/a6_queries.h"

namespace dgp::grader::entries {

using MeshMaker = std::function<Mesh(std::uint64_t seed)>;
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

// A mesh maker that ignores the seed, or jitters with it.
inline MeshMaker fixed(std::function<Mesh()> make) {
  return [make = std::move(make)](std::uint64_t) { return make(); };
}
inline MeshMaker jittered_by_seed(std::function<Mesh()> make, double fraction = 0.2) {
  return [make = std::move(make), fraction](std::uint64_t seed) {
    return jittered(make(), fraction, seed);
  };
}

// A6: a query test; `queries` draws its items on the input with the test's seed.
using QueryMaker = std::function<std::vector<QueryItem>(const Mesh& input, std::uint64_t seed)>;
TestCase query_test(std::string id, std::string title, TestKind kind, double points, MeshMaker mesh,
                    QueryMaker queries);
// `count` queries of `kind` (Mesh or Bvh) on `mesh`: a third random points in 1.5 times its
// box, a third at vertices, a third on edges (parts/a6_queries_catalog.cpp).
std::vector<QueryItem> mesh_point_queries(QueryKind kind, const Mesh& mesh, std::uint64_t seed,
                                          std::size_t count);

// A2: `scheme` (linear_subdivide, ...) with `settings` ("levels=2") on `mesh`.
TestCase subdivision_test(std::string id, std::string title, TestKind kind, double points,
                          std::string_view scheme, std::vector<std::string> settings,
                          MeshMaker mesh);
// A closed triangle mesh whose two poles have valence n; a closed prism of two n-gons
// (parts/a2_subdivision_catalog.cpp).
Mesh bipyramid(int n);
Mesh prism(int n);

}  // namespace dgp::grader::entries
