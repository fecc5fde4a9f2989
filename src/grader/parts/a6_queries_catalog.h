#pragma once
// Part A6's shorthands for catalog entries (a6_queries_catalog.cpp,
// reference/grading/a6_queries_hidden.cpp).

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "grader/catalog_helpers.h"
#include "grader/parts/a6_queries.h"

namespace dgp::grader::entries {

// A query test; `queries` draws its items on the input with the test's seed.
using QueryMaker = std::function<std::vector<QueryItem>(const Mesh& input, std::uint64_t seed)>;
TestCase query_test(std::string id, std::string title, TestKind kind, double points, MeshMaker mesh,
                    QueryMaker queries);
// `count` items made by `make(rng, k)`, the generator seeded by the test.
QueryMaker drawn(std::size_t count, std::function<QueryItem(std::mt19937_64&, std::size_t)> make);
// `count` queries of `kind` (Mesh or Bvh) on `mesh`: a third random points in 1.5 times its
// box, a third at vertices, a third on edges (parts/a6_queries_catalog.cpp).
std::vector<QueryItem> mesh_point_queries(QueryKind kind, const Mesh& mesh, std::uint64_t seed,
                                          std::size_t count);

// `mesh` with `count` random vertices (drawn with `seed`) moved through the middle of its
// box to the far side (v -> middle - 1.3 (v - middle)): their faces pierce those opposite.
Mesh pushed_through(Mesh mesh, std::size_t count, std::uint64_t seed);
// `count` pairs of triangles with corners in the lattice {0, ..., n}^3: for small n, every
// kind of degenerate contact (parts/a6_queries_catalog_intersect.cpp).
QueryMaker lattice_pairs(std::size_t count, int n);

}  // namespace dgp::grader::entries

namespace dgp::grader {
// A6x, the extra credit of handout A6 §7 (parts/a6_queries_catalog_intersect.cpp).
void add_a6_intersection_tests(std::vector<TestCase>& tests);
}  // namespace dgp::grader
