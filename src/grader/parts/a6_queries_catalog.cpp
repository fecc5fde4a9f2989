// A6's visible tests (handout A6: closest points, BVH, rays). Judged by judge_queries()
// against the framework's queries; hidden tests in reference/grading/a6_queries_hidden.cpp. A6 is
// worth 50 points with its hidden tests (40 visible).

#include "grader/parts/a6_queries_catalog.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "mesh/builder.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"
#include "query/closest_point.h"

namespace dgp::grader {

namespace entries {

TestCase query_test(std::string id, std::string title, TestKind kind, double points, MeshMaker mesh,
                    QueryMaker queries) {
  TestCase test;
  test.part = kQueriesPart;
  test.spec = QuerySpec{std::move(queries)};
  test.id = std::move(id);
  test.assignment = "A6";
  test.title = std::move(title);
  test.kind = kind;
  test.points = points;
  test.make_mesh = std::move(mesh);
  return test;
}

std::vector<QueryItem> mesh_point_queries(QueryKind kind, const Mesh& mesh, std::uint64_t seed,
                                          std::size_t count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const BoundingBox box = bounding_box(mesh);
  const glm::dvec3 size = box.max - box.min;
  std::vector<QueryItem> items;
  for (std::size_t k = 0; k < count; ++k) {
    QueryItem q;
    q.kind = kind;
    if (k % 3 == 0) {
      q.p = box.min - 0.25 * size + 1.5 * glm::dvec3(unit(rng), unit(rng), unit(rng)) * size;
    } else if (k % 3 == 1) {
      q.p = mesh.vertex(Index(rng() % mesh.n_vertices())).position();
    } else {
      const Halfedge h = mesh.edge(Index(rng() % mesh.n_edges())).halfedge();
      q.p = h.vertex().position() + unit(rng) * (h.tip().position() - h.vertex().position());
    }
    items.push_back(q);
  }
  return items;
}

QueryMaker drawn(std::size_t count, std::function<QueryItem(std::mt19937_64&, std::size_t)> make) {
  return [count, make = std::move(make)](const Mesh&, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<QueryItem> items;
    for (std::size_t k = 0; k < count; ++k) items.push_back(make(rng, k));
    return items;
  };
}

}  // namespace entries

namespace {

using namespace entries;
using K = TestKind;
using Rng = std::mt19937_64;

double unit(Rng& rng) { return std::uniform_real_distribution<double>(0, 1)(rng); }
glm::dvec3 random_point(Rng& rng, double extent) {
  return extent * glm::dvec3(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
}

QueryItem triangle_query(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                         const glm::dvec3& c) {
  return {QueryKind::Triangle, p, glm::dvec3(0.0), a, b, c};
}

QueryItem random_triangle_query(Rng& rng, std::size_t) {
  return triangle_query(random_point(rng, 2), random_point(rng, 1), random_point(rng, 1),
                        random_point(rng, 1));
}

// Collinear corners, a repeated corner, a single point, and a sliver 1e-10 thick.
QueryItem degenerate_triangle_query(Rng& rng, std::size_t k) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1), p = random_point(rng, 2);
  switch (k % 4) {
    case 0: return triangle_query(p, a, b, a + (3 * unit(rng) - 1) * (b - a));
    case 1: return triangle_query(p, a, b, k % 8 == 1 ? b : a);
    case 2: return triangle_query(p, a, a, a);
    default: return triangle_query(p, a, b, 0.5 * (a + b) + glm::dvec3(1e-10, 0, 0));
  }
}

// Query points exactly at a corner, on a side, inside, or off a side in the plane.
QueryItem feature_query(Rng& rng, std::size_t k) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
  const glm::dvec3 t[3] = {a, b, c};
  const std::size_t i = rng() % 3;
  const glm::dvec3 u = t[i], w = t[(i + 1) % 3];
  const double s = unit(rng);
  switch (k % 4) {
    case 0: return triangle_query(u, a, b, c);
    case 1: return triangle_query(u + s * (w - u), a, b, c);
    case 2: return triangle_query((a + b + c) / 3.0 + 0.3 * s * (u - (a + b + c) / 3.0), a, b, c);
    default: return triangle_query(u + (1 + s) * (w - u), a, b, c);  // past a corner, in line
  }
}

QueryItem ray_query(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a,
                    const glm::dvec3& b, const glm::dvec3& c) {
  return {QueryKind::Ray, o, d, a, b, c};
}

// Rays aimed at a random point of the plane near the triangle: about half hit.
QueryItem random_ray(Rng& rng, std::size_t k) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
  const glm::dvec3 o = random_point(rng, 3);
  const double u = 1.4 * unit(rng) - 0.2, v = 1.4 * unit(rng) - 0.2;
  const glm::dvec3 target = (1 - u - v) * a + u * b + v * c;
  return ray_query(o, (k % 5 == 4 ? -1.0 : 1.0) * (target - o), a, b, c);  // some point away
}

// Zero-area triangles (always a miss), rays in the plane, and rays through corners and sides.
QueryItem degenerate_ray(Rng& rng, std::size_t k) {
  const glm::dvec3 a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
  const glm::dvec3 o = random_point(rng, 3);
  switch (k % 5) {
    case 0: return ray_query(o, a - o, a, b, a + 2.0 * (b - a));
    case 1: return ray_query(o, b - o, a, b, b);
    case 2: return ray_query(a - (b - a), b - a, a, b, c);     // along a side, in the plane
    case 3: return ray_query(o, c - o, a, b, c);               // through a corner
    default: return ray_query(o, 0.5 * (a + b) - o, a, b, c);  // through a side's midpoint
  }
}

// Exactly representable rays at the right isoceles triangle of legs 4 (det a power of two,
// so u, v and t are exact): through corners, sides and the inside, from above or below;
// starting on the triangle (t = 0); just outside a side; and at a triangle whose first two
// corners coincide (always a miss, never NaN).
QueryItem exact_ray(Rng& rng, std::size_t k) {
  const glm::dvec3 a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
  const glm::dvec3 on[7] = {a, b, c, {2, 0, 0}, {0, 1.5, 0}, {2.5, 1.5, 0}, {1, 1, 0}};
  const glm::dvec3 d(0.5 * double(rng() % 3) - 0.5, 0.25 * double(rng() % 3) - 0.25,
                     k % 2 ? 1.0 : -1.0);
  const glm::dvec3 target = on[k % 7];
  switch (k % 5) {
    case 0: return ray_query(target, d, a, b, c);            // starts on it: t = 0
    case 1: return ray_query(target - 2.0 * d, d, a, b, a);  // b == a: zero area
    case 2: return ray_query(target - 2.0 * d, d, a, a, c);  // the first two corners coincide
    case 3: return ray_query(target + glm::dvec3(0, -0.25, 0) - 2.0 * d, d, a, b, c);
    default: return ray_query(target - 2.0 * d, d, k % 3 ? a : b, k % 3 ? b : a, c);
  }
}

// A well-shaped triangle of size 10^-6 .. 10^3 at 10^0 .. 10^5 of its size from the origin:
// proper whatever its scale or position.
struct Placed {
  glm::dvec3 a, b, c;
  double size;
};
Placed placed_triangle(Rng& rng, std::size_t k) {
  const double size = std::pow(10.0, double(k % 10) - 6);
  const glm::dvec3 offset = std::pow(10.0, double(k % 6)) * size * random_point(rng, 1);
  Placed t{offset + size * random_point(rng, 1), offset + size * random_point(rng, 1),
           offset + size * random_point(rng, 1), size};
  // Slivers too, thin (relative area 1e-3) but well conditioned: thinner ones cost the
  // usual barycentric methods their precision (errors grow like 1 / area^2).
  if (k % 4 == 3) {
    const glm::dvec3 side = t.b - t.a;
    const glm::dvec3 across = glm::normalize(glm::cross(side, random_point(rng, 1)));
    t.c = 0.5 * (t.a + t.b) + 1e-3 * glm::length(side) * across;
  }
  if (query::is_degenerate_triangle(t.a, t.b, t.c)) t.c = t.a + size * glm::dvec3(0.1, 0.9, 0.3);
  return t;
}

QueryItem scaled_ray(Rng& rng, std::size_t k) {
  const Placed t = placed_triangle(rng, k);
  const double u = 0.2 + 0.3 * unit(rng), v = 0.2 + 0.3 * unit(rng);
  const glm::dvec3 target = (1 - u - v) * t.a + u * t.b + v * t.c;
  const glm::dvec3 o = target + t.size * random_point(rng, 2);
  return ray_query(o, target - o, t.a, t.b, t.c);
}

QueryItem scaled_triangle_query(Rng& rng, std::size_t k) {
  const Placed t = placed_triangle(rng, k);
  if (k % 7 == 6) return triangle_query(t.a + t.size * random_point(rng, 1), t.a, t.a, t.c);
  return triangle_query((t.a + t.b + t.c) / 3.0 + t.size * random_point(rng, 1), t.a, t.b, t.c);
}

// Two copies of a grid, 1 apart, facing each other: a point halfway is exactly as far from
// both, at two different nearest points (the contract's tie rule).
Mesh facing_grids() {
  PolygonSoup soup = to_soup(grid(4, 4));
  const std::size_t n = soup.positions.size(), faces = soup.n_faces();
  for (std::size_t v = 0; v < n; ++v)
    soup.positions.push_back(soup.positions[v] + glm::dvec3(0, 0, 1));
  for (std::size_t f = 0; f < faces; ++f) {
    std::vector<Index> face(soup.face(f).begin(), soup.face(f).end());
    std::reverse(face.begin(), face.end());
    for (Index& v : face) v += Index(n);
    soup.add_face(std::span(face.data(), face.size()));
  }
  return mesh_from_soup(soup);
}

std::vector<QueryItem> tie_queries(const Mesh&, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<QueryItem> items;
  for (std::size_t k = 0; k < 60; ++k) {
    QueryItem q;
    q.kind = k % 2 ? QueryKind::Bvh : QueryKind::Mesh;
    q.p = {std::ldexp(double(rng() % 64), -6), std::ldexp(double(rng() % 64), -6), 0.5};
    items.push_back(q);
  }
  return items;
}

const MeshMaker kSphere2 = jittered_by_seed([] { return icosphere(2); }, 0.1);
const MeshMaker kSphere3 = jittered_by_seed([] { return icosphere(3); }, 0.1);

void add_triangle(std::vector<TestCase>& tests) {
  tests.push_back(query_test("A6.triangle.random", "closest_point_on_triangle: 300 random queries",
                             K::Random, 4, fixed(single_triangle),
                             drawn(300, random_triangle_query)));
  tests.push_back(query_test(
      "A6.triangle.degenerate", "closest_point_on_triangle: collinear, repeated and sliver corners",
      K::Boundary, 4, fixed(single_triangle), drawn(200, degenerate_triangle_query)));
  tests.push_back(query_test("A6.triangle.on_features",
                             "closest_point_on_triangle: points at corners, on sides, inside",
                             K::Boundary, 4, fixed(single_triangle), drawn(200, feature_query)));
  tests.push_back(query_test("A6.triangle.bad_input",
                             "closest_point_on_triangle throws InvalidInput for a NaN", K::Refusal,
                             2, fixed(single_triangle), [](const Mesh&, std::uint64_t) {
                               return std::vector<QueryItem>{
                                   {QueryKind::BadInput, glm::dvec3(0.0), glm::dvec3(0.0),
                                    glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}};
                             }));
  tests.push_back(query_test("A6.triangle.scaled",
                             "closest_point_on_triangle: triangles of size 1e-6 to 1e3, far from "
                             "the origin, slivers, a repeated first corner",
                             K::Boundary, 1, fixed(single_triangle),
                             drawn(200, scaled_triangle_query)));
}

void add_mesh_and_bvh(std::vector<TestCase>& tests) {
  tests.push_back(query_test("A6.mesh.naive",
                             "closest_point_on_mesh: 90 points around a jittered icosphere",
                             K::Random, 4, kSphere2, [](const Mesh& mesh, std::uint64_t seed) {
                               return mesh_point_queries(QueryKind::Mesh, mesh, seed, 90);
                             }));
  tests.push_back(query_test(
      "A6.bvh.structure", "build_bvh: a valid BVH of a jittered icosphere", K::Easy, 5, kSphere3,
      [](const Mesh&, std::uint64_t) { return std::vector<QueryItem>{{QueryKind::BuildBvh}}; }));
  tests.push_back(query_test("A6.bvh.same_answers",
                             "closest_point_bvh: 300 points, the same answers as the naive query",
                             K::Random, 4, kSphere3, [](const Mesh& mesh, std::uint64_t seed) {
                               return mesh_point_queries(QueryKind::Bvh, mesh, seed, 300);
                             }));
  // Timed by the judge from outside (timing.h): these naive queries in one run, as many
  // BVH queries per naive one as timing.cpp asks in another, the BVH built there.
  TestCase timing =
      query_test("A6.bvh.timing_ratio",
                 "closest_point_bvh is 10 times as fast as the naive query (icosphere 5)", K::Easy,
                 4, fixed([] { return icosphere(5); }), [](const Mesh& mesh, std::uint64_t seed) {
                   return mesh_point_queries(QueryKind::Mesh, mesh, seed, 100);
                 });
  tests.push_back(query_test("A6.mesh.ties",
                             "closest_point_on_mesh and _bvh: points as far from two faces that "
                             "do not share their nearest points",
                             K::Boundary, 1, fixed(facing_grids), tie_queries));
  timing.timeout_seconds = 30;
  query_spec(timing).min_speedup = 10;
  tests.push_back(std::move(timing));
}

void add_ray(std::vector<TestCase>& tests) {
  tests.push_back(query_test("A6.ray.random", "ray_triangle_intersect: 300 random rays", K::Random,
                             3, fixed(single_triangle), drawn(300, random_ray)));
  tests.push_back(query_test("A6.ray.degenerate",
                             "ray_triangle_intersect: zero-area triangles, rays in the plane, "
                             "through corners and sides",
                             K::Boundary, 2, fixed(single_triangle), drawn(200, degenerate_ray)));
  TestCase exact = query_test("A6.ray.exact_edges",
                              "ray_triangle_intersect: exact rays through corners and sides, from "
                              "the triangle (t = 0), and at repeated corners",
                              K::Boundary, 1, fixed(single_triangle), drawn(140, exact_ray));
  query_spec(exact).exact_edges = true;
  tests.push_back(std::move(exact));
  tests.push_back(query_test("A6.ray.scaled",
                             "ray_triangle_intersect: triangles of size 1e-6 to 1e3, far from the "
                             "origin, and slivers",
                             K::Boundary, 1, fixed(single_triangle), drawn(200, scaled_ray)));
}

}  // namespace

void add_a6_queries_tests(std::vector<TestCase>& tests) {
  add_triangle(tests);
  add_mesh_and_bvh(tests);
  add_ray(tests);
  add_a6_intersection_tests(tests);
}

}  // namespace dgp::grader
