// Foundation benchmarks, each side by side with OpenMesh on the same data: building from a
// soup, validation against one circulator traversal, garbage collection, traversal, and
// memory per face. Names are task/side/dataset; bench/summarize.py pairs them.
#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>

#include <benchmark/benchmark.h>

#include "fixtures.h"
#include "mesh/builder.h"
#include "mesh/validate.h"
#include "ours_side.h"

namespace dgp::bench {
namespace {

using Body = std::function<void(benchmark::State&, const Dataset&)>;

template <class F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Skips the benchmark when the shared meshes could not be built or disagree.
bool usable(benchmark::State& state, const Fixture& f) {
  if (f.error.empty()) return true;
  state.SkipWithError(f.error.c_str());
  return false;
}

void build_ours(benchmark::State& state, const Dataset& data) {
  for (auto _ : state) {
    Mesh mesh;
    state.SetIterationTime(seconds([&] { mesh = mesh_from_soup(data.soup); }));
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

void build_openmesh_loops(benchmark::State& state, const Dataset& data, bool reserve) {
  // The reserved edge count is taken from our mesh, built once outside the timing.
  const std::size_t edges = reserve ? fixture(data).ours.n_edges() : 0;
  for (auto _ : state) {
    OmMesh mesh;
    state.SetIterationTime(seconds([&] { build_openmesh(data.soup, edges, mesh); }));
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

void validate_ours(benchmark::State& state, const Dataset& data) {
  const Fixture& f = fixture(data);
  if (!usable(state, f)) return;
  for (auto _ : state) {
    const ValidationReport report = validate(f.ours);
    benchmark::DoNotOptimize(report.total);
  }
}

template <class MeshT>
void traverse_side(benchmark::State& state, const MeshT& mesh) {
  for (auto _ : state) benchmark::DoNotOptimize(traverse(mesh));
}

void traverse_ours(benchmark::State& state, const Dataset& data) {
  const Fixture& f = fixture(data);
  if (usable(state, f)) traverse_side(state, f.ours);
}

void traverse_openmesh(benchmark::State& state, const Dataset& data) {
  const Fixture& f = fixture(data);
  if (usable(state, f)) traverse_side(state, f.openmesh);
}

// Times garbage_collection() only: the copy of the prepared mesh is outside the timing.
template <class MeshT>
void collect(benchmark::State& state, const Fixture& f, const MeshT& prepared) {
  for (auto _ : state) {
    MeshT work = prepared;
    state.SetIterationTime(seconds([&] { work.garbage_collection(); }));
    benchmark::DoNotOptimize(work.n_faces());
  }
  state.counters["deleted_faces"] = double(f.deleted_faces);
}

void gc_ours(benchmark::State& state, const Dataset& data) {
  const Fixture& f = fixture_with_deletions(data);
  if (usable(state, f)) collect(state, f, f.ours_deleted);
}

void gc_openmesh(benchmark::State& state, const Dataset& data) {
  const Fixture& f = fixture_with_deletions(data);
  if (usable(state, f)) collect(state, f, f.openmesh_deleted);
}

void report_memory(benchmark::State& state, std::size_t formula, std::size_t heap,
                   std::size_t faces) {
  state.counters["faces"] = double(faces);
  state.counters["bytes_formula"] = double(formula);
  state.counters["bytes_heap"] = double(heap);
  state.counters["bytes_per_face_formula"] = double(formula) / double(faces);
  state.counters["bytes_per_face_heap"] = double(heap) / double(faces);
}

void memory_ours(benchmark::State& state, const Dataset& data) {
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    const Mesh mesh = mesh_from_soup(data.soup);
    report_memory(state, formula_bytes(mesh), heap_in_use() - before, mesh.n_faces());
  }
}

// OpenMesh built with exactly reserved arrays, so vector growth does not inflate the heap.
void memory_openmesh(benchmark::State& state, const Dataset& data, bool status) {
  const std::size_t edges = fixture(data).ours.n_edges();
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    OmMesh mesh;
    build_openmesh(data.soup, edges, mesh);
    if (status) request_status(mesh);
    report_memory(state, formula_bytes(mesh), heap_in_use() - before, mesh.n_faces());
  }
}

int repetitions() {
  const char* env = std::getenv("DGP_BENCH_REPETITIONS");
  const int n = env ? std::atoi(env) : 5;
  return n > 0 ? n : 5;
}

enum class Clock { Manual, Real, Once };

void add(const std::string& name, const Dataset& data, Clock clock, Body body) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(),
                                         [&data, body](benchmark::State& s) { body(s, data); });
  b->Unit(benchmark::kMillisecond);
  if (clock == Clock::Once) {
    b->Iterations(1);
    return;
  }
  if (clock == Clock::Manual) b->UseManualTime();
  if (clock == Clock::Real) b->UseRealTime();
  b->Repetitions(repetitions())->ReportAggregatesOnly(true);
}

void register_all(const Dataset& d) {
  using namespace std::placeholders;
  const std::string s = "/" + d.name;
  add("build/ours" + s, d, Clock::Manual, build_ours);
  add("build/openmesh" + s, d, Clock::Manual, std::bind(build_openmesh_loops, _1, _2, false));
  add("build/openmesh_reserve" + s, d, Clock::Manual,
      std::bind(build_openmesh_loops, _1, _2, true));
  add("validate/ours" + s, d, Clock::Real, validate_ours);
  add("traverse/ours" + s, d, Clock::Real, traverse_ours);
  add("traverse/openmesh" + s, d, Clock::Real, traverse_openmesh);
  add("gc/ours" + s, d, Clock::Manual, gc_ours);
  add("gc/openmesh" + s, d, Clock::Manual, gc_openmesh);
  add("memory/ours" + s, d, Clock::Once, memory_ours);
  add("memory/openmesh" + s, d, Clock::Once, std::bind(memory_openmesh, _1, _2, false));
  add("memory/openmesh_status" + s, d, Clock::Once, std::bind(memory_openmesh, _1, _2, true));
}

}  // namespace
}  // namespace dgp::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  static const auto datasets = dgp::bench::load_datasets();
  for (const auto& data : datasets) dgp::bench::register_all(data);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
