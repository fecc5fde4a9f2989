#include "datasets.h"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

#include "mesh/io.h"

namespace dgp::bench {

std::vector<glm::dvec3> jittered_grid_positions(int n, std::uint64_t seed) {
  std::vector<glm::dvec3> positions;
  const auto side = static_cast<std::size_t>(n) + 1;
  positions.reserve(side * side);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-0.25, 0.25);
  for (int y = 0; y <= n; ++y) {
    for (int x = 0; x <= n; ++x) {
      // Boundary vertices stay put so the outline remains a square.
      const bool interior = x > 0 && y > 0 && x < n && y < n;
      const double dx = interior ? offset(rng) : 0.0, dy = interior ? offset(rng) : 0.0;
      positions.push_back({(x + dx) / n, (y + dy) / n, 0.0});
    }
  }
  return positions;
}

PolygonSoup jittered_grid_soup(int n, std::uint64_t seed) {
  PolygonSoup soup;
  const auto side = static_cast<std::size_t>(n) + 1;
  soup.positions = jittered_grid_positions(n, seed);
  const std::size_t faces = 2 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  soup.corners.reserve(3 * faces);
  soup.face_begin.reserve(faces + 1);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const auto a = Index(y * side + x), b = a + 1, c = Index(a + side), d = c + 1;
      soup.add_face({a, b, d});  // counter-clockwise seen from +z
      soup.add_face({a, d, c});
    }
  }
  return soup;
}

namespace {

std::vector<std::string> model_paths() {
  std::vector<std::string> paths;
  const char* env = std::getenv("DGP_BENCH_MODELS");
  if (env == nullptr) return paths;
  std::stringstream list(env);
  for (std::string path; std::getline(list, path, ':');)
    if (!path.empty()) paths.push_back(path);
  return paths;
}

}  // namespace

std::vector<Dataset> load_datasets() {
  std::vector<Dataset> datasets;
  datasets.push_back({"grid1M", jittered_grid_soup(708, 20240601)});
  for (const std::string& path : model_paths()) {
    try {
      datasets.push_back({"model:" + std::filesystem::path(path).stem().string(), read_soup(path)});
    } catch (const std::exception& e) {
      std::cerr << "bench: skipping " << path << ": " << e.what() << "\n";
    }
  }
  return datasets;
}

}  // namespace dgp::bench
