#pragma once
// Scenes for the query tests: named triangle lists, some with degenerate triangles, and the
// query counts per scene: 10^5 in the release preset (optimised, unchecked), 2000 in the
// checked and ASan presets (DGP_CHECKED) and in Debug, so every case stays well under 10 s.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../fixtures.h"
#include "mesh/geometry.h"
#include "mesh/io.h"
#include "query/bvh.h"

namespace dgp::test {

#if defined(NDEBUG) && !defined(DGP_CHECKED)
inline constexpr int kQueriesPerScene = 100000;
#else
inline constexpr int kQueriesPerScene = 2000;
#endif

struct TriangleScene {
  std::string name;
  std::vector<query::Triangle> triangles;
};

inline double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

inline Mesh scene_mesh(const std::string& file) {
  return read_mesh(std::string(DGP_SOURCE_DIR) + "/scenes/" + file).mesh;
}

// A jittered grid with a few zero-area triangles mixed in: collinear corners, repeated
// corners, a single point, a sliver.
inline std::vector<query::Triangle> with_degenerate(std::vector<query::Triangle> triangles) {
  triangles.push_back({{0.1, 0.1, 0.2}, {0.4, 0.4, 0.2}, {0.7, 0.7, 0.2}, kNoIndex});
  triangles.push_back({{0.5, 0.2, -0.1}, {0.5, 0.2, -0.1}, {0.9, 0.3, 0.1}, kNoIndex});
  triangles.push_back({{0.3, 0.6, 0.05}, {0.3, 0.6, 0.05}, {0.3, 0.6, 0.05}, kNoIndex});
  triangles.push_back({{0.0, 0.5, 0.1}, {1.0, 0.5, 0.1}, {0.5, 0.5 + 1e-17, 0.1}, kNoIndex});
  return triangles;
}

inline std::vector<TriangleScene> triangle_scenes() {
  std::vector<TriangleScene> scenes;
  scenes.push_back({"icosphere(3)", query::mesh_triangles(icosphere(3))});
  scenes.push_back({"torus(24, 12) jittered 0.3 seed 2 triangulated",
                    query::mesh_triangles(jittered(fan_triangulated(torus(24, 12)), 0.3, 2))});
  scenes.push_back({"grid(20, 20) + degenerate triangles",
                    with_degenerate(query::mesh_triangles(grid(20, 20)))});
  scenes.push_back({"scenes/nefertiti.off", query::mesh_triangles(scene_mesh("nefertiti.off"))});
  return scenes;
}

// Points spread over the scene's box enlarged by half its size, plus (one in eight) corners
// and edge points of its triangles, where ties and exact zeros live.
inline glm::dvec3 query_point(const std::vector<query::Triangle>& triangles, const glm::dvec3& lo,
                              const glm::dvec3& hi, std::mt19937_64& rng) {
  if (rng() % 8 == 0) {
    const query::Triangle& t = triangles[rng() % triangles.size()];
    const double s = uniform01(rng);
    return rng() % 2 ? t.a : t.b + s * (t.c - t.b);
  }
  const glm::dvec3 size = hi - lo;
  return lo - 0.5 * size + 2.0 * size * glm::dvec3(uniform01(rng), uniform01(rng), uniform01(rng));
}

}  // namespace dgp::test
