#pragma once
// The data every foundation benchmark runs on: a seeded, jittered triangulated grid of about
// a million faces, plus any models named in the DGP_BENCH_MODELS environment variable.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/soup.h"

namespace dgp::bench {

struct Dataset {
  std::string name;  // short id used in benchmark names: "grid1M", "model:bunny"
  PolygonSoup soup;
};

// A grid of n x n unit quads, each split into two triangles (2 n^2 faces, (n+1)^2 vertices),
// interior vertices moved by a seeded uniform offset of at most a quarter cell [O(n^2)].
// The (n+1)^2 vertices of a unit grid, interior ones jittered by up to a quarter cell [O(n^2)].
std::vector<glm::dvec3> jittered_grid_positions(int n, std::uint64_t seed);
PolygonSoup jittered_grid_soup(int n, std::uint64_t seed);

// The grid (708 x 708 quads = 1,002,528 triangles) and each readable file listed in
// DGP_BENCH_MODELS (colon-separated paths). A file that cannot be read is reported on
// stderr and skipped.
std::vector<Dataset> load_datasets();

}  // namespace dgp::bench
