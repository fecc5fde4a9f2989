#pragma once
// Soups and checks shared by the builder tests (builder_test.cpp, builder_fuzz_test.cpp).

#include <cstddef>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/builder.h"
#include "mesh/soup.h"
#include "mesh/validate.h"

namespace dgp::builder_test {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline PolygonSoup tetrahedron() {
  PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (auto f : {std::vector<Index>{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}) s.add_face(f);
  return s;
}

// An nx-by-ny grid of quads (or of two triangles per quad), vertices row by row.
inline PolygonSoup grid(Index nx, Index ny, bool is_triangles = false) {
  PolygonSoup s;
  for (Index j = 0; j <= ny; ++j)
    for (Index i = 0; i <= nx; ++i) s.positions.push_back({double(i), double(j), 0.0});
  const auto at = [&](Index i, Index j) { return j * (nx + 1) + i; };
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      const Index a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (!is_triangles) {
        s.add_face({a, b, c, d});
      } else {
        s.add_face({a, b, c});
        s.add_face({a, c, d});
      }
    }
  return s;
}

inline PolygonSoup from_faces(std::size_t n_vertices,
                              const std::vector<std::vector<Index>>& faces) {
  PolygonSoup s;
  for (std::size_t v = 0; v < n_vertices; ++v) s.positions.push_back({double(v), 0.5 * v, 1.0});
  for (const auto& f : faces) s.add_face(f);
  return s;
}

// Soup b appended to soup a as a separate component.
inline PolygonSoup disjoint_union(const PolygonSoup& a, const PolygonSoup& b) {
  PolygonSoup s = a;
  const Index shift = Index(a.positions.size());
  s.positions.insert(s.positions.end(), b.positions.begin(), b.positions.end());
  for (std::size_t f = 0; f < b.n_faces(); ++f) {
    std::vector<Index> face(b.face(f).begin(), b.face(f).end());
    for (Index& v : face) v += shift;
    s.add_face(face);
  }
  return s;
}

// Every mesh the builder returns must pass the whole-mesh validator.
inline void require_valid(const Mesh& m, bool has_isolated = false) {
  ValidateOptions options;
  options.allow_isolated_vertices = has_isolated;
  const ValidationReport report = validate(m, options);
  INFO(report.summary());
  REQUIRE(report.ok());
}

inline std::size_t euler(const Mesh& m) { return m.n_vertices() + m.n_faces() - m.n_edges(); }

}  // namespace dgp::builder_test
