// Local-operation benchmarks: the reference's flip, split, collapse and triangulate per
// operation on ~10k- and ~1M-face meshes (constant time: 1M within 1.5x of 10k), side by
// side with OpenMesh's flip/split/collapse on the same edges, plus the journal's overhead
// (local_ops_journal.cpp). Names are task/side/dataset; bench/summarize_local_ops.py pairs them.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <tuple>

// callgrind.h (Debian package valgrind) is only needed by --count; without it the macros
// are no-ops, nothing is counted and count_instructions.sh fails.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include <benchmark/benchmark.h>

#include "assignment/track.h"
#include "datasets.h"
#include "local_ops_bench.h"
#include "local_ops_data.h"
#include "mesh/builder.h"
#include "mesh/validate.h"
#include "openmesh_side.h"

namespace dgp::bench {
namespace {

constexpr std::size_t kBatch = 200;    // edges (faces) per timed batch
constexpr std::size_t kRegion = 5000;  // vertices of the working set ("local" datasets)
constexpr std::uint64_t kPickSeed = 4242;

using OmHalfedge = OmMesh::HalfedgeHandle;

// One triangle dataset with its batch of edges resolved on both sides and cross-checked.
struct EdgeData {
  std::string name;
  int grid = 0;            // n: the grid has 2 n^2 triangles
  std::size_t region = 0;  // 0: edges drawn from the whole mesh
  bool patch = false;      // edges of one compact patch (pick_edges)
  std::string error;
  Mesh ours;
  OmMesh openmesh;  // with status attributes (needed to collapse)
  std::vector<Index> edges;
  std::vector<OmHalfedge> halfedges;  // a -> b, as ours
};

// --- the batches, one per operation and side; each returns the operations applied ---

std::size_t flip_ours(Mesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (Index e : d.edges) done += reference::flip_edge(m, m.edge(e)).has_value();
  return done;
}
std::size_t split_ours(Mesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (Index e : d.edges) done += reference::split_edge(m, m.edge(e)).has_value();
  return done;
}
std::size_t collapse_ours(Mesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (Index e : d.edges) done += reference::collapse_edge(m, m.edge(e)).has_value();
  return done;
}

// OpenMesh's checks are counted on its side, as our refusal checks are on ours.
std::size_t flip_openmesh(OmMesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (OmHalfedge h : d.halfedges) {
    const auto e = m.edge_handle(h);
    if (!m.is_flip_ok(e)) continue;
    m.flip(e);
    ++done;
  }
  return done;
}
std::size_t split_openmesh(OmMesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (OmHalfedge h : d.halfedges) {
    const auto mid = (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))) * 0.5;
    done += m.split(m.edge_handle(h), mid).is_valid();
  }
  return done;
}
// OpenMesh keeps the halfedge's to-vertex, as ours keeps b; it goes to the midpoint first.
std::size_t collapse_openmesh(OmMesh& m, const EdgeData& d) {
  std::size_t done = 0;
  for (OmHalfedge h : d.halfedges) {
    if (!m.is_collapse_ok(h)) continue;
    const auto to = m.to_vertex_handle(h);
    m.set_point(to, (m.point(m.from_vertex_handle(h)) + m.point(to)) * 0.5);
    m.collapse(h);
    ++done;
  }
  return done;
}

using OursBatch = std::size_t (*)(Mesh&, const EdgeData&);
using OmBatch = std::size_t (*)(OmMesh&, const EdgeData&);
struct OpRow {
  const char* task;
  OursBatch ours;
  OmBatch openmesh;
};
constexpr OpRow kOpRows[] = {{"flip", flip_ours, flip_openmesh},
                             {"split", split_ours, split_openmesh},
                             {"collapse", collapse_ours, collapse_openmesh}};

// Runs every batch once on copies: both sides must apply the same number of operations and
// end with the same counts, and ours must be valid.
std::string cross_check(const EdgeData& d) {
  for (const OpRow& op : kOpRows) {
    Mesh ours = d.ours;
    OmMesh om = d.openmesh;
    const std::size_t a = op.ours(ours, d), b = op.openmesh(om, d);
    om.garbage_collection();
    const std::string what = std::string(op.task) + " on " + d.name + ": ";
    if (a != b)
      return what + "ours applied " + std::to_string(a) + ", OpenMesh " + std::to_string(b);
    if (ours.n_vertices() != om.n_vertices() || ours.n_edges() != om.n_edges() ||
        ours.n_faces() != om.n_faces())
      return what + "counts differ after the batch";
    if (!validate(ours).ok()) return what + "our result is invalid";
  }
  return {};
}

void prepare(EdgeData& d) {
  const PolygonSoup soup = jittered_grid_soup(d.grid, 20240601);
  d.ours = mesh_from_soup(soup);
  if (build_openmesh(soup, 0, d.openmesh) > 0) throw InvalidInput("OpenMesh refused faces");
  request_status(d.openmesh);
  const auto pairs = pick_edges(d.ours, kBatch, d.region, kPickSeed, d.patch);
  d.edges = resolve_edges(d.ours, pairs);
  for (const VertexPair& p : pairs) {
    const OmHalfedge h =
        d.openmesh.find_halfedge(OmMesh::VertexHandle(int(p.a)), OmMesh::VertexHandle(int(p.b)));
    if (!h.is_valid()) throw InvalidInput("OpenMesh has no edge v" + std::to_string(p.a));
    d.halfedges.push_back(h);
  }
  d.error = cross_check(d);
}

const EdgeData& edge_data(const std::string& name, int grid, std::size_t region, bool patch) {
  static std::map<std::string, std::unique_ptr<EdgeData>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<EdgeData>();
    slot->name = name, slot->grid = grid, slot->region = region, slot->patch = patch;
    try {
      prepare(*slot);
    } catch (const std::exception& e) {
      slot->error = e.what();
    }
  }
  return *slot;
}

// Room for a batch of splits, so a copy's exactly sized arrays do not reallocate (O(n))
// inside the timing; OpenMesh gets the same.
void make_room(Mesh& m, std::size_t ops) {
  m.reserve(m.vertex_slots() + ops, m.edge_slots() + 3 * ops, m.face_slots() + 2 * ops);
}
void make_room(OmMesh& m, std::size_t ops) {
  m.reserve(m.n_vertices() + ops, m.n_edges() + 3 * ops, m.n_faces() + 2 * ops);
}

// Reads the records around every edge of the batch, as the operations will: a fresh copy
// of a large mesh leaves the cache holding its far end, and a cold working set would time
// the memory, not the operation (grid1M-spread keeps the edges far apart instead).
std::size_t warm(const Mesh& m, const EdgeData& d) {
  std::size_t sum = 0;
  auto ring = [&](Vertex v) {
    for (Halfedge h : v.outgoing())
      sum += h.tip().index() + h.face().index() + Index(h.tip().position().x);
  };
  for (Index e : d.edges)
    for (Vertex v : {m.edge(e).v0(), m.edge(e).v1()})
      for (Vertex w : v.neighbors()) ring(w);  // the refusal checks look one ring further
  return sum;
}
std::size_t warm(const OmMesh& m, const EdgeData& d) {
  std::size_t sum = 0;
  auto ring = [&](OmMesh::VertexHandle v) {
    for (auto o = m.cvoh_iter(v); o.is_valid(); ++o)
      sum += std::size_t(m.to_vertex_handle(*o).idx() + m.face_handle(*o).idx()) +
             std::size_t(m.point(m.to_vertex_handle(*o))[0]);
  };
  for (OmHalfedge h : d.halfedges)
    for (auto v : {m.from_vertex_handle(h), m.to_vertex_handle(h)})
      for (auto w = m.cvv_iter(v); w.is_valid(); ++w) ring(*w);
  return sum;
}

// Page faults this thread has taken so far: the kernel's time for them (zeroing fresh
// pages of the reserved array tails) counts as this thread's CPU time but is not our code.
long page_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt + u.ru_majflt;
}

// Times a batch on a fresh copy per iteration (the copy is not timed); the reported time
// is per operation attempted.
template <class MeshT, class Batch>
void time_batch(benchmark::State& state, const EdgeData& d, const MeshT& prepared, Batch batch) {
  if (!d.error.empty()) return state.SkipWithError(d.error.c_str());
  std::size_t done = 0;
  long faults = 0;
  Samples samples;
  for (auto _ : state) {
    MeshT work = prepared;
    make_room(work, d.edges.size());
    benchmark::DoNotOptimize(warm(work, d));
    const long before = page_faults();
    samples.add(state, timed([&] { done = batch(work, d); }), double(d.edges.size()));
    faults += page_faults() - before;
  }
  samples.report(state);
  state.counters["faults"] = double(faults) / double(state.iterations());
  state.counters["batch"] = double(d.edges.size());
  state.counters["applied"] = double(done);
}

// --- triangulate (ours only: OpenMesh's TriMesh has no polygons) ---

struct FaceData {
  std::string error;
  Mesh mesh;
  std::vector<Index> faces;
};

const FaceData& quad_data(int grid, std::size_t region, bool patch) {
  static std::map<std::tuple<int, std::size_t, bool>, std::unique_ptr<FaceData>> cache;
  auto& slot = cache[{grid, region, patch}];
  if (!slot) {
    slot = std::make_unique<FaceData>();
    slot->mesh = mesh_from_soup(jittered_quad_grid_soup(grid, 20240601));
    slot->faces = pick_faces(slot->mesh, kBatch, region, kPickSeed, patch);
  }
  return *slot;
}

std::size_t triangulate_batch(Mesh& work, const FaceData& d) {
  std::size_t done = 0;
  for (Index f : d.faces) done += reference::triangulate_face(work, work.face(f)).has_value();
  return done;
}

void triangulate_ours(benchmark::State& state, int grid, std::size_t region, bool patch) {
  const FaceData& d = quad_data(grid, region, patch);
  std::size_t done = 0;
  long faults = 0;
  Samples samples;
  for (auto _ : state) {
    Mesh work = d.mesh;
    make_room(work, d.faces.size());
    const long before = page_faults();
    const Timing s = timed([&] { done = triangulate_batch(work, d); });
    samples.add(state, s, double(d.faces.size()));
    faults += page_faults() - before;
  }
  samples.report(state);
  state.counters["faults"] = double(faults) / double(state.iterations());
  state.counters["batch"] = double(d.faces.size());
  state.counters["applied"] = double(done);
}

// --- registration ---

struct Size {
  const char* name;
  int tri_grid, quad_grid;
  std::size_t region;
  int iterations;
  bool patch = false;
};
// 2 * 71^2 = 10,082 and 2 * 708^2 = 1,002,528 triangles; 100^2 and 1000^2 quads. The
// "-patch" datasets take the batch from one compact patch (pick_edges), so the working
// set is about the same few pages at both sizes.
constexpr Size kSizes[] = {{"grid10k", 71, 100, kRegion, 400},
                           {"grid1M", 708, 1000, kRegion, 5},
                           {"grid10k-patch", 71, 100, 0, 400, true},
                           {"grid1M-patch", 708, 1000, 0, 5, true},
                           {"grid1M-spread", 708, 1000, 0, 5}};

bool is_spread(const Size& s) { return s.region == 0 && !s.patch; }

// grid1M-spread (informational) only with DGP_BENCH_SPREAD=1: a 1M-face copy per
// iteration makes each 1M dataset take minutes.
void register_ops() {
  const char* spread = std::getenv("DGP_BENCH_SPREAD");
  for (const Size& s : kSizes) {
    if (is_spread(s) && !(spread && std::string(spread) == "1")) continue;
    for (const OpRow& op : kOpRows) {
      const std::string name = s.name;
      add(std::string(op.task) + "/ours/" + name, s.iterations, [=](benchmark::State& st) {
        const EdgeData& d = edge_data(name, s.tri_grid, s.region, s.patch);
        time_batch(st, d, d.ours, op.ours);
      });
      add(std::string(op.task) + "/openmesh/" + name, s.iterations, [=](benchmark::State& st) {
        const EdgeData& d = edge_data(name, s.tri_grid, s.region, s.patch);
        time_batch(st, d, d.openmesh, op.openmesh);
      });
    }
    add(std::string("triangulate/ours/") + s.name, s.iterations,
        [=](benchmark::State& st) { triangulate_ours(st, s.quad_grid, s.region, s.patch); });
  }
}

// --- instruction counts (bench/count_instructions.sh) ---

// Runs f between CALLGRIND_START_INSTRUMENTATION and STOP (no-ops outside valgrind).
template <class F>
std::size_t instrumented(F&& f) {
  CALLGRIND_START_INSTRUMENTATION;
  const std::size_t done = f();
  CALLGRIND_STOP_INSTRUMENTATION;
  return done;
}

// `spec` = task/side/dataset as the benchmark names: prepares the data as the benchmark
// does, then applies the batch once with only the batch instrumented. Prints
// "applied N of M"; returns 0, or 1 when the spec is unknown or the data failed its check.
int count_batch(const std::string& spec) {
  const auto cut = spec.find('/'), cut2 = spec.find('/', cut + 1);
  if (cut == std::string::npos || cut2 == std::string::npos)
    return std::fprintf(stderr, "--count: expected task/side/dataset, got %s\n", spec.c_str()), 1;
  const std::string task = spec.substr(0, cut), side = spec.substr(cut + 1, cut2 - cut - 1),
                    dataset = spec.substr(cut2 + 1);
  for (const Size& s : kSizes) {
    if (dataset != s.name) continue;
    std::size_t done = 0, batch = 0;
    if (task == "triangulate" && side == "ours") {
      const FaceData& d = quad_data(s.quad_grid, s.region, s.patch);
      Mesh work = d.mesh;
      make_room(work, d.faces.size());
      done = instrumented([&] { return triangulate_batch(work, d); }), batch = d.faces.size();
    }
    for (const OpRow& op : kOpRows) {
      if (task != op.task) continue;
      const EdgeData& d = edge_data(s.name, s.tri_grid, s.region, s.patch);
      if (!d.error.empty()) return std::printf("%s\n", d.error.c_str()), 1;
      if (side == "ours") {
        Mesh work = d.ours;
        make_room(work, d.edges.size());
        done = instrumented([&] { return op.ours(work, d); }), batch = d.edges.size();
      } else if (side == "openmesh") {
        OmMesh work = d.openmesh;
        make_room(work, d.edges.size());
        done = instrumented([&] { return op.openmesh(work, d); }), batch = d.edges.size();
      }
    }
    if (batch == 0) break;
    std::printf("%s: applied %zu of %zu\n", spec.c_str(), done, batch);
    return 0;
  }
  std::fprintf(stderr, "unknown benchmark %s\n", spec.c_str());
  return 1;
}

}  // namespace

void add(const std::string& name, int iterations, std::function<void(benchmark::State&)> body) {
  benchmark::RegisterBenchmark(name.c_str(), std::move(body))
      ->Unit(benchmark::kNanosecond)
      ->UseManualTime()
      ->Iterations(iterations)
      ->Repetitions(repetitions())
      ->ReportAggregatesOnly(true);
}

int repetitions() {
  const char* env = std::getenv("DGP_BENCH_REPETITIONS");
  const int n = env ? std::atoi(env) : 5;
  return n > 0 ? n : 5;
}

}  // namespace dgp::bench

// `--count=task/side/dataset` applies one batch for callgrind instead of benchmarking.
int main(int argc, char** argv) {
  const std::string count = "--count=";
  if (argc == 2 && std::string(argv[1]).rfind(count, 0) == 0)
    return dgp::bench::count_batch(argv[1] + count.size());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  dgp::bench::register_ops();
  dgp::bench::register_journal();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
