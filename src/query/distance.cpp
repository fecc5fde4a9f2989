// Mesh-to-mesh distances. Sampling picks a triangle with probability proportional to its
// area (binary search in the running sum of areas) and a point uniform in it (square-root
// warp of two uniforms). The vertices are added to each side's points because the extreme
// distances of two meshes often sit at corners (e.g. a translated convex polytope), which
// random points would only approach.
#include "query/distance.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <glm/geometric.hpp>

#include "mesh/errors.h"
#include "mesh/geometry.h"
#include "query/bvh.h"

namespace dgp::query {
namespace {

constexpr std::size_t kMaxSamples = 100'000'000;

// Uniform in [0, 1) from the engine's raw 64 bits: the same on every standard library,
// unlike std::uniform_real_distribution.
double uniform(std::mt19937_64& engine) { return double(engine() >> 11) * 0x1.0p-53; }

struct Directed {
  double max = 0, sum = 0, sum_squares = 0;
  std::size_t count = 0;
};

Directed directed(const std::vector<glm::dvec3>& points, const TriangleBvh& target) {
  Directed d;
  for (const glm::dvec3& p : points) {
    const double distance = target.closest_point(p).distance;
    d.max = std::max(d.max, distance);
    d.sum += distance;
    d.sum_squares += distance * distance;
  }
  d.count = points.size();
  return d;
}

std::vector<glm::dvec3> side_points(const Mesh& mesh, std::size_t samples, std::uint64_t seed) {
  std::vector<glm::dvec3> points = sample_surface(mesh, samples, seed);
  for (Vertex v : mesh.vertices()) points.push_back(v.position());
  return points;
}

}  // namespace

std::vector<glm::dvec3> sample_surface(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  if (mesh.n_faces() == 0) throw InvalidInput("sample_surface: the mesh has no faces");
  if (count > kMaxSamples)
    throw InvalidInput("sample_surface: " + std::to_string(count) + " samples (at most " +
                       std::to_string(kMaxSamples) + ")");
  const std::vector<Triangle> triangles = mesh_triangles(mesh);
  std::vector<double> running(triangles.size());
  double total = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    total += 0.5 * glm::length(glm::cross(t.b - t.a, t.c - t.a));
    running[i] = total;
  }
  std::mt19937_64 engine(seed);
  std::vector<glm::dvec3> points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (!(total > 0)) {  // all faces flat: their corners, in turn
      const Triangle& t = triangles[k / 3 % triangles.size()];
      points.push_back(k % 3 == 0 ? t.a : k % 3 == 1 ? t.b : t.c);
      continue;
    }
    const double pick = uniform(engine) * total;
    const std::size_t i = std::min<std::size_t>(
        std::upper_bound(running.begin(), running.end(), pick) - running.begin(),
        triangles.size() - 1);
    const double s = std::sqrt(uniform(engine)), r = uniform(engine);
    const Triangle& t = triangles[i];
    points.push_back((1 - s) * t.a + s * (1 - r) * t.b + s * r * t.c);
  }
  return points;
}

MeshDistance mesh_distance(const Mesh& a, const Mesh& b, const SamplingOptions& options) {
  if (a.n_faces() == 0 || b.n_faces() == 0)
    throw InvalidInput(std::string("mesh_distance: mesh ") + (a.n_faces() == 0 ? "a" : "b") +
                       " has no faces");
  const TriangleBvh bvh_a = TriangleBvh::from_mesh(a), bvh_b = TriangleBvh::from_mesh(b);
  const Directed ab = directed(side_points(a, options.samples, options.seed), bvh_b);
  const Directed ba = directed(side_points(b, options.samples, options.seed + 1), bvh_a);
  MeshDistance d;
  d.hausdorff_a_to_b = ab.max;
  d.hausdorff_b_to_a = ba.max;
  d.hausdorff = std::max(ab.max, ba.max);
  const double n = double(ab.count + ba.count);
  d.mean = (ab.sum + ba.sum) / n;
  d.rms = std::sqrt((ab.sum_squares + ba.sum_squares) / n);
  d.diagonal = bounding_box(a).diagonal();
  d.samples = options.samples;
  d.seed = options.seed;
  return d;
}

}  // namespace dgp::query
