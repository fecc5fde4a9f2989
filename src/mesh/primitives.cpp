// Generated meshes. Each one is written as a polygon soup and handed to the builder, so a
// primitive is valid exactly when the builder accepts it; the face lists below are ordered
// counter-clockwise seen from outside (for planar meshes, seen from +z).
#include "mesh/primitives.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh/builder.h"
#include "mesh/errors.h"
#include "mesh/soup.h"

namespace dgp {
namespace {

// Large enough for every lesson and test, small enough that a typo in a scene file cannot
// ask for gigabytes: icosphere(8) has 1.3M faces, icosphere(9) would have 5.2M.
constexpr std::uint64_t kMaxFaces = std::uint64_t(1) << 21;

void require_at_least(const char* function, const char* name, int value, int minimum) {
  if (value < minimum)
    throw InvalidInput(std::string(function) + ": " + name + " must be at least " +
                       std::to_string(minimum) + " (got " + std::to_string(value) + ")");
}

// The product of the factors, saturated just above kMaxFaces so it cannot overflow.
std::uint64_t face_count(std::initializer_list<std::uint64_t> factors) {
  std::uint64_t product = 1;
  for (std::uint64_t f : factors) product = std::min(product * f, kMaxFaces + 1);
  return product;
}

void require_face_budget(const char* function, std::initializer_list<std::uint64_t> factors) {
  if (const std::uint64_t faces = face_count(factors); faces > kMaxFaces)
    throw InvalidInput(std::string(function) + ": the parameters ask for more than " +
                       std::to_string(kMaxFaces) + " faces");
}

glm::dvec3 on_circle(double radius, double angle, double z) {
  return {radius * std::cos(angle), radius * std::sin(angle), z};
}

// Subdivides every triangle into four, placing each edge midpoint once (keyed by its
// endpoints) and projecting it onto the unit sphere.
void subdivide_on_sphere(std::vector<glm::dvec3>& positions, std::vector<Index>& triangles) {
  std::unordered_map<std::uint64_t, Index> midpoint;
  midpoint.reserve(triangles.size());
  auto middle = [&](Index a, Index b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, is_new] = midpoint.try_emplace(key, Index(positions.size()));
    if (is_new) positions.push_back(glm::normalize(positions[a] + positions[b]));
    return it->second;
  };
  std::vector<Index> finer;
  finer.reserve(4 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const Index a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    const Index ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
  }
  triangles = std::move(finer);
}

// Adds the band of quads (or two triangles per quad) joining ring `lower` to ring `upper`
// (n vertices each, counter-clockwise seen from +z, `upper` above); its faces face outward.
void add_band(PolygonSoup& soup, Index lower, Index upper, Index n, bool triangles) {
  for (Index j = 0; j < n; ++j) {
    const Index a = lower + j, b = lower + (j + 1) % n;
    const Index c = upper + (j + 1) % n, d = upper + j;
    if (triangles) {
      soup.add_face({a, b, c});
      soup.add_face({a, c, d});
    } else {
      soup.add_face({a, b, c, d});
    }
  }
}

// Triangulates the annulus between two concentric rings of n_in and n_out vertices (both
// starting at angle 0, counter-clockwise), always advancing along the ring whose next
// vertex comes first in angle. The comparison is done in integers so it is exact.
void zip_rings(PolygonSoup& soup, Index inner, Index n_in, Index outer, Index n_out) {
  Index i = 0, j = 0;
  while (i < n_in || j < n_out) {
    const Index vi = inner + i % n_in, vj = outer + j % n_out;
    const bool advance_outer =
        i == n_in || (j < n_out && std::uint64_t(j + 1) * n_in < std::uint64_t(i + 1) * n_out);
    if (advance_outer) {
      soup.add_face({vi, vj, outer + (j + 1) % n_out});
      ++j;
    } else {
      soup.add_face({vi, vj, inner + (i + 1) % n_in});
      ++i;
    }
  }
}

// A uniform double in [-1, 1) from one raw 64-bit draw: 53 random mantissa bits, so the
// result does not depend on the standard library's distributions.
double symmetric_unit(std::mt19937_64& engine) { return double(engine() >> 11) * 0x1.0p-52 - 1.0; }

// A uniform point of the unit ball, by rejection from the cube (about 1.9 draws of 3).
glm::dvec3 random_in_ball(std::mt19937_64& engine) {
  for (;;) {
    const double x = symmetric_unit(engine), y = symmetric_unit(engine), z = symmetric_unit(engine);
    if (x * x + y * y + z * z <= 1.0) return {x, y, z};
  }
}

}  // namespace

Mesh tetrahedron() {
  // Alternate corners of the cube [-1, 1]^3, scaled onto the unit sphere.
  const double s = 1.0 / std::sqrt(3.0);
  PolygonSoup soup;
  soup.positions = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  soup.add_face({0, 1, 2});
  soup.add_face({0, 3, 1});
  soup.add_face({0, 2, 3});
  soup.add_face({1, 3, 2});
  return mesh_from_soup(soup);
}

Mesh cube() {
  PolygonSoup soup;
  for (int i = 0; i < 8; ++i)  // bit 0 -> x, bit 1 -> y, bit 2 -> z
    soup.positions.push_back({(i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5});
  soup.add_face({0, 2, 3, 1});  // z = -0.5
  soup.add_face({4, 5, 7, 6});  // z = +0.5
  soup.add_face({0, 1, 5, 4});  // y = -0.5
  soup.add_face({2, 6, 7, 3});  // y = +0.5
  soup.add_face({0, 4, 6, 2});  // x = -0.5
  soup.add_face({1, 3, 7, 5});  // x = +0.5
  return mesh_from_soup(soup);
}

Mesh icosphere(int levels) {
  require_at_least("icosphere", "levels", levels, 0);
  if (levels > 8)
    throw InvalidInput("icosphere: levels must be at most 8 (got " + std::to_string(levels) +
                       "; 20 * 4^levels faces)");
  const double t = std::numbers::phi;
  std::vector<glm::dvec3> positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                       {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                       {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (glm::dvec3& p : positions) p = glm::normalize(p);
  constexpr Index kFaces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<Index> triangles;
  for (const auto& face : kFaces)
    triangles.insert(triangles.end(), std::begin(face), std::end(face));
  for (int level = 0; level < levels; ++level) subdivide_on_sphere(positions, triangles);
  PolygonSoup soup;
  soup.positions = std::move(positions);
  soup.corners = std::move(triangles);
  soup.face_begin.reserve(soup.corners.size() / 3 + 1);
  for (std::size_t c = 3; c <= soup.corners.size(); c += 3) soup.face_begin.push_back(c);
  return mesh_from_soup(soup);
}

Mesh uv_sphere(int slices, int stacks) {
  require_at_least("uv_sphere", "slices", slices, 3);
  require_at_least("uv_sphere", "stacks", stacks, 2);
  require_face_budget("uv_sphere", {std::uint64_t(slices), std::uint64_t(stacks)});
  const Index n = Index(slices), rings = Index(stacks - 1);
  PolygonSoup soup;
  soup.positions.push_back({0, 0, 1});
  for (Index i = 1; i <= rings; ++i) {
    const double polar = std::numbers::pi * i / stacks;
    for (Index j = 0; j < n; ++j)
      soup.positions.push_back(
          on_circle(std::sin(polar), 2 * std::numbers::pi * j / n, std::cos(polar)));
  }
  soup.positions.push_back({0, 0, -1});
  const Index south = Index(soup.positions.size() - 1), last = 1 + (rings - 1) * n;
  for (Index j = 0; j < n; ++j) soup.add_face({0, 1 + j, 1 + (j + 1) % n});
  // Ring indices grow downward, so ring i + 1 is the band's lower ring.
  for (Index i = 0; i + 1 < rings; ++i) add_band(soup, 1 + (i + 1) * n, 1 + i * n, n, false);
  for (Index j = 0; j < n; ++j) soup.add_face({south, last + (j + 1) % n, last + j});
  return mesh_from_soup(soup);
}

Mesh torus(int major_segments, int minor_segments, double major_radius, double minor_radius) {
  require_at_least("torus", "major_segments", major_segments, 3);
  require_at_least("torus", "minor_segments", minor_segments, 3);
  require_face_budget("torus", {std::uint64_t(major_segments), std::uint64_t(minor_segments)});
  if (!(minor_radius > 0) || !(major_radius > minor_radius) ||
      !std::isfinite(major_radius + minor_radius))
    throw InvalidInput("torus: radii must satisfy 0 < minor < major < infinity (got major " +
                       std::to_string(major_radius) + ", minor " + std::to_string(minor_radius) +
                       ")");
  const Index n = Index(major_segments), m = Index(minor_segments);
  PolygonSoup soup;
  for (Index i = 0; i < n; ++i) {
    const double theta = 2 * std::numbers::pi * i / n;
    for (Index j = 0; j < m; ++j) {
      const double phi = 2 * std::numbers::pi * j / m;
      const double ring = major_radius + minor_radius * std::cos(phi);
      soup.positions.push_back(on_circle(ring, theta, minor_radius * std::sin(phi)));
    }
  }
  auto id = [&](Index i, Index j) { return (i % n) * m + j % m; };
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < m; ++j)
      soup.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return mesh_from_soup(soup);
}

Mesh grid(int nx, int ny, bool triangles) {
  require_at_least("grid", "nx", nx, 1);
  require_at_least("grid", "ny", ny, 1);
  require_face_budget("grid", {std::uint64_t(nx), std::uint64_t(ny), triangles ? 2u : 1u});
  PolygonSoup soup;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) soup.positions.push_back({double(i) / nx, double(j) / ny, 0.0});
  const Index row = Index(nx + 1);
  for (Index j = 0; j < Index(ny); ++j) {
    for (Index i = 0; i < Index(nx); ++i) {
      const Index a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      if (triangles) {  // every diagonal runs from (i, j) to (i + 1, j + 1)
        soup.add_face({a, b, c});
        soup.add_face({a, c, d});
      } else {
        soup.add_face({a, b, c, d});
      }
    }
  }
  return mesh_from_soup(soup);
}

Mesh disk(int rings, int sectors) {
  require_at_least("disk", "rings", rings, 1);
  require_at_least("disk", "sectors", sectors, 3);
  require_face_budget("disk", {std::uint64_t(sectors), std::uint64_t(rings), std::uint64_t(rings)});
  // Ring k has k * sectors vertices at radius k / rings, so triangles stay close to
  // equilateral all the way out (with 6 sectors the inside is the regular hexagonal lattice).
  PolygonSoup soup;
  soup.positions.push_back({0, 0, 0});
  std::vector<Index> ring_begin = {0};
  for (int k = 1; k <= rings; ++k) {
    ring_begin.push_back(Index(soup.positions.size()));
    const Index count = Index(k * sectors);
    for (Index t = 0; t < count; ++t)
      soup.positions.push_back(on_circle(double(k) / rings, 2 * std::numbers::pi * t / count, 0.0));
  }
  const Index n = Index(sectors);
  for (Index t = 0; t < n; ++t) soup.add_face({0, 1 + t, 1 + (t + 1) % n});
  for (Index k = 2; k <= Index(rings); ++k)
    zip_rings(soup, ring_begin[k - 1], (k - 1) * n, ring_begin[k], k * n);
  return mesh_from_soup(soup);
}

Mesh cylinder(int slices, int stacks, bool triangles) {
  require_at_least("cylinder", "slices", slices, 3);
  require_at_least("cylinder", "stacks", stacks, 1);
  require_face_budget("cylinder",
                      {std::uint64_t(slices), std::uint64_t(stacks), triangles ? 2u : 1u});
  const Index n = Index(slices);
  PolygonSoup soup;
  for (int k = 0; k <= stacks; ++k)
    for (Index j = 0; j < n; ++j)
      soup.positions.push_back(
          on_circle(1.0, 2 * std::numbers::pi * j / n, double(k) / stacks - 0.5));
  for (Index k = 0; k < Index(stacks); ++k) add_band(soup, k * n, (k + 1) * n, n, triangles);
  return mesh_from_soup(soup);
}

Mesh schwarz_lantern(int slices, int stacks) {
  require_at_least("schwarz_lantern", "slices", slices, 3);
  require_at_least("schwarz_lantern", "stacks", stacks, 1);
  require_face_budget("schwarz_lantern", {2, std::uint64_t(slices), std::uint64_t(stacks)});
  // Odd rings are rotated by half a slice; every vertex lies on the unit cylinder.
  const Index n = Index(slices);
  PolygonSoup soup;
  for (int k = 0; k <= stacks; ++k)
    for (Index j = 0; j < n; ++j)
      soup.positions.push_back(
          on_circle(1.0, std::numbers::pi * (2.0 * j + (k % 2)) / n, double(k) / stacks - 0.5));
  for (Index k = 0; k < Index(stacks); ++k) {
    // Relabel so that upper vertex u(j) always sits between lower vertices j and j + 1.
    const Index lower = k * n, upper = (k + 1) * n, shift = (k % 2 == 0) ? 0 : 1;
    auto u = [&](Index j) { return upper + (j + shift) % n; };
    for (Index j = 0; j < n; ++j) {
      soup.add_face({lower + j, lower + (j + 1) % n, u(j)});
      soup.add_face({u(j), lower + (j + 1) % n, u(j + 1)});
    }
  }
  return mesh_from_soup(soup);
}

void jitter(Mesh& mesh, double fraction, std::uint64_t seed) {
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw InvalidInput("jitter: fraction must be in [0, 1] (got " + std::to_string(fraction) + ")");
  // Radii come from the original positions, so the result does not depend on the order in
  // which vertices move; moving each end by less than half of the edge keeps it non-zero.
  std::vector<double> radius(mesh.vertex_slots(), std::numeric_limits<double>::infinity());
  for (Edge e : mesh.edges()) {
    const double length = glm::length(e.v1().position() - e.v0().position());
    radius[e.v0().index()] = std::min(radius[e.v0().index()], length);
    radius[e.v1().index()] = std::min(radius[e.v1().index()], length);
  }
  std::mt19937_64 engine(seed);
  for (Vertex v : mesh.vertices()) {
    const glm::dvec3 offset = random_in_ball(engine);  // drawn for every vertex: stable sequence
    if (std::isfinite(radius[v.index()]))
      v.set_position(v.position() + fraction * radius[v.index()] * offset);
  }
}

}  // namespace dgp
