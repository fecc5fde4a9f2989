#pragma once
// Meshes and checks shared by the validator tests (validate_test.cpp,
// validate_local_test.cpp): soups, hand-linked meshes the builder would refuse, and
// "does the report name this invariant at this element".

#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/builder.h"
#include "mesh/validate.h"

namespace dgp::validate_test {

inline constexpr ElementKind kV = ElementKind::Vertex;
inline constexpr ElementKind kH = ElementKind::Halfedge;
inline constexpr ElementKind kE = ElementKind::Edge;
inline constexpr ElementKind kF = ElementKind::Face;

inline PolygonSoup tetrahedron_soup() {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (auto f : {std::vector<Index>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) soup.add_face(f);
  return soup;
}

// nx * ny unit cells in the plane z = 0, vertex (i, j) at index j * (nx + 1) + i; each cell a
// quad or two triangles split along (i, j)-(i+1, j+1).
inline PolygonSoup grid_soup(Index nx, Index ny, bool triangles) {
  PolygonSoup soup;
  for (Index j = 0; j <= ny; ++j)
    for (Index i = 0; i <= nx; ++i) soup.positions.push_back({double(i), double(j), 0.0});
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      const Index a = j * (nx + 1) + i, b = a + 1, c = b + nx + 1, d = a + nx + 1;
      if (!triangles) soup.add_face({a, b, c, d});
      if (triangles) soup.add_face({a, b, c}), soup.add_face({a, c, d});
    }
  }
  return soup;
}

inline Mesh tetrahedron_mesh() { return mesh_from_soup(tetrahedron_soup()); }
inline Mesh triangle_grid(Index n = 4) { return mesh_from_soup(grid_soup(n, n, true)); }
inline Mesh quad_grid(Index n = 3) { return mesh_from_soup(grid_soup(n, n, false)); }

// A tetrahedron plus a triangle and a vertex that were erased (no garbage collection yet):
// valid, with erased slots v4-v7, e6-e8, f4.
inline Mesh tetrahedron_with_garbage() {
  PolygonSoup soup = tetrahedron_soup();
  for (glm::dvec3 p : {glm::dvec3(5, 0, 0), {6, 0, 0}, {5, 1, 0}}) soup.positions.push_back(p);
  soup.add_face({4, 5, 6});
  Mesh m = mesh_from_soup(soup);
  m.erase(m.face(4));
  for (Index e = 6; e < 9; ++e) m.erase(m.edge(e));
  for (Index v = 4; v < 7; ++v) m.erase(m.vertex(v));
  m.erase(m.new_vertex({9, 9, 9}));
  return m;
}

// Links a soup by hand through the setter API, without the builder's checks, so that tests
// can make what the builder refuses (an hourglass vertex, a pinched face, duplicate edges).
// Corners (a, b) and (b, a) share an edge unless {a, b} is in `separate`. A boundary
// halfedge is linked to the first free boundary halfedge leaving its tip.
inline Mesh raw_mesh(const PolygonSoup& soup,
                     const std::set<std::pair<Index, Index>>& separate = {}) {
  Mesh m;
  for (const glm::dvec3& p : soup.positions) m.new_vertex(p);
  std::map<std::pair<Index, Index>, Index> waiting;  // (a, b) -> free halfedge a->b
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto corners = soup.face(f);
    const Face face = m.new_face();
    std::vector<Halfedge> cycle;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Index a = corners[i], b = corners[(i + 1) % corners.size()];
      const bool glue = !separate.count({std::min(a, b), std::max(a, b)});
      auto it = waiting.find({a, b});
      Halfedge h;
      if (glue && it != waiting.end()) {
        h = m.halfedge(it->second);
        waiting.erase(it);
      } else {
        h = m.new_edge(m.vertex(a), m.vertex(b));
        if (glue) waiting[{b, a}] = h.twin().index();
      }
      h.set_face(face);
      m.vertex(a).set_halfedge(h);
      cycle.push_back(h);
    }
    for (std::size_t i = 0; i < cycle.size(); ++i) cycle[i].set_next(cycle[(i + 1) % cycle.size()]);
    face.set_halfedge(cycle[0]);
  }
  std::multimap<Index, Halfedge> boundary_from;
  for (Halfedge h : m.halfedges())
    if (h.is_boundary()) boundary_from.insert({h.vertex().index(), h});
  for (Halfedge h : m.halfedges()) {
    if (!h.is_boundary()) continue;
    auto it = boundary_from.find(h.twin().vertex().index());
    h.set_next(it->second);
    it->second.vertex().set_halfedge(it->second);
    boundary_from.erase(it);
  }
  return m;
}

inline Halfedge find_halfedge(const Mesh& m, Index a, Index b) {
  for (Halfedge h : m.halfedges())
    if (h.vertex().index() == a && h.tip().index() == b) return h;
  FAIL("no halfedge v" << a << " -> v" << b);
  return {};
}

inline std::vector<Index> all_edges_between(const Mesh& m, Index a, Index b) {
  std::vector<Index> edges;
  for (Edge e : m.edges())
    if (std::minmax(e.v0().index(), e.v1().index()) == std::minmax(a, b))
      edges.push_back(e.index());
  return edges;
}

inline bool names(const ValidationReport& r, Invariant invariant, ElementKind kind, Index index) {
  return std::any_of(r.violations.begin(), r.violations.end(), [&](const Violation& v) {
    return v.invariant == invariant && v.kind == kind && v.index == index;
  });
}

inline bool only(const ValidationReport& r, Invariant invariant) {
  return std::all_of(r.violations.begin(), r.violations.end(),
                     [&](const Violation& v) { return v.invariant == invariant; });
}

// The whole-mesh report names (invariant, element); so does the local report for `region`.
inline void expect_named(const Mesh& m, Invariant invariant, ElementKind kind, Index index,
                         const LocalRegion& region, bool is_only = false,
                         const ValidateOptions& options = {}) {
  const ValidationReport whole = validate(m, options), local = validate_local(m, region, options);
  INFO("expected " << element_name(kind, index) << ": " << invariant_name(invariant));
  INFO("validate:\n" << whole.summary() << "validate_local:\n" << local.summary());
  CHECK_FALSE(whole.ok());
  CHECK(names(whole, invariant, kind, index));
  CHECK(names(local, invariant, kind, index));
  if (is_only) CHECK(only(whole, invariant));
  if (is_only) CHECK(only(local, invariant));
}

}  // namespace dgp::validate_test
