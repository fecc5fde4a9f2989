// The journal's overhead on a seeded random sequence of flips, splits and collapses on a
// ~100k-face grid: the raw reference operations, the same through Ops without a journal,
// and through Ops with a Journal attached (target: at most 2x the raw time), also on a
// ~10k-face grid that fits in the cache (the CPU cost alone); and seeking
// 10,000 steps back and forth (target: under 50 ms).
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "assignment/ops.h"
#include "datasets.h"
#include "journal/journal.h"
#include "local_ops_bench.h"
#include "mesh/builder.h"

namespace dgp::bench {
namespace {

constexpr int kGrid = 224;             // 2 * 224^2 = 100,352 triangles
constexpr int kSmallGrid = 71;         // 2 * 71^2 = 10,082 triangles: fits in the cache
constexpr std::size_t kSteps = 10000;  // operations per sequence, steps per seek
constexpr std::uint64_t kSequenceSeed = 99;

const Mesh& grid(int n) {
  static std::map<int, Mesh> meshes;
  auto [it, added] = meshes.try_emplace(n);
  if (added) it->second = mesh_from_soup(jittered_grid_soup(n, 20240601));
  return it->second;
}
const Mesh& grid100k() { return grid(kGrid); }

// The draws of one sequence: low 2 bits pick the operation (flip twice as often as split
// or collapse, so the size stays put), the rest the edge.
const std::vector<std::uint64_t>& draws() {
  static const std::vector<std::uint64_t> values = [] {
    std::mt19937_64 rng(kSequenceSeed);
    std::vector<std::uint64_t> v(kSteps);
    for (auto& x : v) x = rng();
    return v;
  }();
  return values;
}

// The first live edge at or after the drawn slot (the same on every side: the sequences
// produce the same meshes).
Edge drawn_edge(Mesh& m, std::uint64_t x) {
  Index e = Index((x >> 2) % m.edge_slots());
  while (m.is_erased(ElementKind::Edge, e)) e = Index((e + 1) % m.edge_slots());
  return m.edge(e);
}

template <class Run>
std::size_t run_sequence(Mesh& m, Run run) {
  std::size_t applied = 0;
  for (std::uint64_t x : draws()) applied += run(int(x & 3), drawn_edge(m, x));
  return applied;
}

std::size_t raw_op(Mesh& m, int op, Edge e) {
  if (op == 2) return reference::split_edge(m, e).has_value();
  if (op == 3) return reference::collapse_edge(m, e).has_value();
  return reference::flip_edge(m, e).has_value();
}

std::size_t ops_op(Ops& ops, int op, Edge e) {
  if (op == 2) return ops.split(e).has_value();
  if (op == 3) return ops.collapse(e).has_value();
  return ops.flip(e).has_value();
}

enum class Side { Raw, Ops, OpsJournal };

// One sequence on a fresh copy, timed per operation; the copy, the journal's initial copy
// and the teardown are outside the timing. Returns the operations applied and the steps.
std::pair<std::size_t, std::size_t> run_side(Side side, int n, benchmark::State& state,
                                             Samples& samples) {
  Mesh m = grid(n);
  m.reserve(m.vertex_slots() + kSteps, m.edge_slots() + 3 * kSteps, m.face_slots() + 2 * kSteps);
  std::optional<Journal> journal;
  if (side == Side::OpsJournal) journal.emplace(m);
  OpsOptions options;
  options.track = &reference_track();
  options.journal = journal ? &*journal : nullptr;
  std::optional<Ops> ops;
  if (side != Side::Raw) ops.emplace(m, options);
  std::size_t applied = 0;
  const Timing t = timed([&] {
    applied = side == Side::Raw
                  ? run_sequence(m, [&](int op, Edge e) { return raw_op(m, op, e); })
                  : run_sequence(m, [&](int op, Edge e) { return ops_op(*ops, op, e); });
  });
  samples.add(state, t, double(kSteps));
  return {applied, journal ? journal->size() : 0};
}

void sequence(benchmark::State& state, Side side) {
  std::pair<std::size_t, std::size_t> done;
  Samples samples;
  for (auto _ : state) done = run_side(side, kGrid, state, samples);
  samples.report(state);
  state.counters["applied"] = double(done.first);
  state.counters["steps"] = double(done.second);
}

// The three sides one after the other in every iteration, so that their ratios see the
// same machine load; the iteration time reported is the journaled side's.
void interleaved(benchmark::State& state, int n) {
  Samples raw, ops, journal;
  for (auto _ : state) {
    run_side(Side::Raw, n, state, raw);
    run_side(Side::Ops, n, state, ops);
    run_side(Side::OpsJournal, n, state, journal);
  }
  raw.report(state, "raw_");
  ops.report(state, "ops_");
  journal.report(state, "journal_");
  state.counters["ratio_ops_raw"] = ops.median_cpu() / raw.median_cpu();
  state.counters["ratio_journal_raw"] = journal.median_cpu() / raw.median_cpu();
  state.counters["ratio_journal_ops"] = journal.median_cpu() / ops.median_cpu();
}

// A journal of kSteps operation steps on its own mesh, recorded once.
struct Recorded {
  Mesh mesh = grid100k();
  std::optional<Journal> journal;
};

Recorded& recorded() {
  static Recorded r;
  if (!r.journal) {
    r.journal.emplace(r.mesh);
    OpsOptions options;
    options.track = &reference_track();
    options.journal = &*r.journal;
    Ops ops(r.mesh, options);
    std::mt19937_64 rng(kSequenceSeed);
    while (r.journal->size() < kSteps) {
      const std::uint64_t x = rng();
      ops_op(ops, int(x & 3), drawn_edge(r.mesh, x));
    }
  }
  return r;
}

// One iteration: seek to step 0, then back to the last step (the time of the round trip).
void seek_round_trip(benchmark::State& state) {
  Journal& journal = *recorded().journal;
  Samples samples;
  for (auto _ : state) {
    samples.add(state, timed([&] {
                  journal.seek(0);
                  journal.seek(journal.size());
                }));
  }
  samples.report(state);
  double images[3] = {0, 0, 0};
  for (std::size_t k = 1; k <= journal.size(); ++k) {
    const StepDelta& d = journal.step(k)->delta;
    images[0] += double(d.halfedges().size()), images[1] += double(d.vertices().size());
    images[2] += double(d.faces().size());
  }
  state.counters["halfedge_images_per_step"] = images[0] / double(journal.size());
  state.counters["vertex_images_per_step"] = images[1] / double(journal.size());
  state.counters["face_images_per_step"] = images[2] / double(journal.size());
  state.counters["steps"] = double(journal.size());
  state.counters["bytes_per_step"] = double(journal.bytes()) / double(journal.size());
}

}  // namespace

void register_journal() {
  add("journal/raw/grid100k", 20, [](benchmark::State& s) { sequence(s, Side::Raw); });
  add("journal/ops/grid100k", 20, [](benchmark::State& s) { sequence(s, Side::Ops); });
  add("journal/ops_journal/grid100k", 20,
      [](benchmark::State& s) { sequence(s, Side::OpsJournal); });
  add("journal/interleaved/grid100k", 15, [](benchmark::State& s) { interleaved(s, kGrid); });
  add("journal/interleaved/grid10k", 15, [](benchmark::State& s) { interleaved(s, kSmallGrid); });
  add("seek/ours/grid100k", 20, seek_round_trip);
}

}  // namespace dgp::bench
