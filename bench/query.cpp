// Query benchmarks: our TriangleBvh (src/query) side by side with CGAL's AABB tree on the
// same triangles and the same query points: build time, and nearest-point queries on
// points spread through the bounding box and on points just off the surface. Before
// anything is timed, both sides answer the same points and must agree on the distances.
// Run with bench/query_run.sh (median of DGP_BENCH_REPETITIONS runs, default 5).
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "mesh/builder.h"
#include "mesh/geometry.h"
#include "mesh/io.h"
#include "mesh/primitives.h"
#include "query/bvh.h"
#include "query_cgal.h"

namespace dgp::bench {
namespace {

// Points spread through a sphere's box include its centre, the worst case of a nearest-
// point search (every triangle nearly equidistant), so that set is smaller.
constexpr std::size_t kQueries = 100000, kBoxQueries = 10000;

struct QueryData {
  std::string name;
  std::vector<query::Triangle> triangles;
  std::vector<glm::dvec3> box_points, surface_points;
  double diagonal = 0;
  std::string error;  // set when the two sides disagree
};

double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// Points uniform in the mesh's box grown by 10% per side, and points on random triangles
// moved off the surface by up to 1% of the diagonal along the triangle normal.
void make_points(QueryData& d, const BoundingBox& box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const glm::dvec3 size = box.max - box.min, lo = box.min - 0.1 * size;
  for (std::size_t k = 0; k < kBoxQueries; ++k)
    d.box_points.push_back(lo + 1.2 * size * glm::dvec3(uniform(rng), uniform(rng), uniform(rng)));
  for (std::size_t k = 0; k < kQueries; ++k) {
    const query::Triangle& t = d.triangles[rng() % d.triangles.size()];
    const double s = std::sqrt(uniform(rng)), r = uniform(rng);
    const glm::dvec3 n = glm::cross(t.b - t.a, t.c - t.a);
    const double len = glm::length(n);
    const glm::dvec3 offset = len > 0 ? (2 * uniform(rng) - 1) * 0.01 * d.diagonal / len * n : n;
    d.surface_points.push_back((1 - s) * t.a + s * (1 - r) * t.b + s * r * t.c + offset);
  }
}

QueryData make_data(const std::string& name, const Mesh& mesh) {
  QueryData d;
  d.name = name;
  d.triangles = query::mesh_triangles(mesh);
  const BoundingBox box = bounding_box(mesh);
  d.diagonal = box.diagonal();
  make_points(d, box, 7);
  return d;
}

// The 1.3M-triangle sphere (icosphere(8), jittered) and the files in DGP_BENCH_MODELS.
std::vector<QueryData> load_query_data() {
  std::vector<QueryData> all;
  Mesh sphere = icosphere(8);
  jitter(sphere, 0.2, 1);
  all.push_back(make_data("sphere1M", sphere));
  if (const char* models = std::getenv("DGP_BENCH_MODELS")) {
    std::string list(models);
    for (std::size_t at = 0; at <= list.size();) {
      const std::size_t end = std::min(list.find(':', at), list.size());
      const std::string file = list.substr(at, end - at);
      at = end + 1;
      if (file.empty()) continue;
      try {
        all.push_back(
            make_data("model:" + file.substr(file.find_last_of('/') + 1), read_mesh(file).mesh));
      } catch (const std::exception& error) {
        std::cerr << "skipping " << file << ": " << error.what() << '\n';
      }
    }
  }
  return all;
}

// Both sides answer the first 10000 points of each set; distances must agree to 1e-9 of
// the diagonal, or every benchmark of this dataset reports the error instead of a time.
void cross_check(QueryData& d) {
  const query::TriangleBvh ours(d.triangles);
  CgalTree cgal(d.triangles);
  cgal.build();
  cgal.accelerate();
  double worst = 0;
  for (const auto* points : {&d.box_points, &d.surface_points})
    for (std::size_t k = 0; k < std::min<std::size_t>(10000, points->size()); ++k) {
      const glm::dvec3& p = (*points)[k];
      worst = std::max(worst, std::abs(ours.closest_point(p).distance - cgal.closest_distance(p)));
    }
  std::cerr << d.name << ": " << d.triangles.size() << " triangles; largest distance difference "
            << "ours vs CGAL on 20000 points: " << worst << " (diagonal " << d.diagonal << ")\n";
  if (worst > 1e-9 * d.diagonal) d.error = "ours and CGAL disagree by " + std::to_string(worst);
}

double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void build_ours(benchmark::State& state, const QueryData& d) {
  for (auto _ : state) {
    std::vector<query::Triangle> copy = d.triangles;
    std::optional<query::TriangleBvh> bvh;
    state.SetIterationTime(seconds([&] { bvh.emplace(std::move(copy)); }));
    benchmark::DoNotOptimize(bvh->node_count());
  }
}

void build_cgal(benchmark::State& state, const QueryData& d, bool with_kd_tree) {
  for (auto _ : state) {
    CgalTree tree(d.triangles);
    state.SetIterationTime(seconds([&] {
      tree.build();
      if (with_kd_tree) tree.accelerate();
    }));
  }
}

template <class Query>
void run_queries(benchmark::State& state, const std::vector<glm::dvec3>& points, Query&& query) {
  for (auto _ : state) {
    double sum = 0;
    for (const glm::dvec3& p : points) sum += query(p);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * points.size()));
}

void closest_ours(benchmark::State& state, const QueryData& d, bool surface) {
  static std::map<std::string, query::TriangleBvh> trees;
  if (!trees.count(d.name)) trees.emplace(d.name, query::TriangleBvh(d.triangles));
  const query::TriangleBvh& bvh = trees.at(d.name);
  run_queries(state, surface ? d.surface_points : d.box_points,
              [&](const glm::dvec3& p) { return bvh.closest_point(p).distance; });
}

void closest_cgal(benchmark::State& state, const QueryData& d, bool surface) {
  static std::map<std::string, std::unique_ptr<CgalTree>> trees;
  if (!trees.count(d.name)) {
    auto tree = std::make_unique<CgalTree>(d.triangles);
    tree->build();
    tree->accelerate();
    trees.emplace(d.name, std::move(tree));
  }
  const CgalTree& tree = *trees.at(d.name);
  run_queries(state, surface ? d.surface_points : d.box_points,
              [&](const glm::dvec3& p) { return tree.closest_distance(p); });
}

int repetitions() {
  const char* env = std::getenv("DGP_BENCH_REPETITIONS");
  const int n = env ? std::atoi(env) : 5;
  return n > 0 ? n : 5;
}

void add(const std::string& name, QueryData& d, bool manual,
         std::function<void(benchmark::State&, const QueryData&)> body) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [&d, body](benchmark::State& state) {
    if (!d.error.empty()) {
      state.SkipWithError(d.error.c_str());
      return;
    }
    body(state, d);
  });
  b->Unit(benchmark::kMillisecond)->Repetitions(repetitions())->ReportAggregatesOnly(true);
  if (manual)
    b->UseManualTime();
  else
    b->UseRealTime();
}

void register_all(QueryData& d) {
  using namespace std::placeholders;
  const std::string s = "/" + d.name;
  add("build/ours" + s, d, true, build_ours);
  add("build/cgal_tree" + s, d, true, std::bind(build_cgal, _1, _2, false));
  add("build/cgal_tree_kd" + s, d, true, std::bind(build_cgal, _1, _2, true));
  add("closest_box/ours" + s, d, false, std::bind(closest_ours, _1, _2, false));
  add("closest_box/cgal" + s, d, false, std::bind(closest_cgal, _1, _2, false));
  add("closest_surface/ours" + s, d, false, std::bind(closest_ours, _1, _2, true));
  add("closest_surface/cgal" + s, d, false, std::bind(closest_cgal, _1, _2, true));
}

}  // namespace
}  // namespace dgp::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  static auto data = dgp::bench::load_query_data();
  for (auto& d : data) {
    dgp::bench::cross_check(d);
    dgp::bench::register_all(d);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
