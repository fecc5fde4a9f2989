#include "viewer/core/algorithms.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "mesh/errors.h"

namespace dgp::viewer {
namespace {

// A random live edge, or a null handle after many erased slots in a row.
Edge random_edge(Mesh& mesh, std::mt19937_64& rng) {
  if (mesh.edge_slots() == 0) return {};
  std::uniform_int_distribution<Index> pick(0, Index(mesh.edge_slots() - 1));
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Index e = pick(rng);
    if (!mesh.is_erased(ElementKind::Edge, e)) return mesh.edge(e);
  }
  return {};
}

// Flips, splits and collapses random edges, an iteration marker every `per_iteration`
// operations: a stand-in to step through until the assignment algorithms land.
void random_local_operations(Ops& ops, const Parameters& p) {
  const auto count = std::size_t(parameter(p, "count"));
  const auto per_iteration = std::max<std::size_t>(1, std::size_t(parameter(p, "per_iteration")));
  const auto seed = std::uint64_t(parameter(p, "seed"));
  std::mt19937_64 rng(seed);
  ops.phase("random local operations (seed " + std::to_string(seed) + ")");
  for (std::size_t i = 0; i < count; ++i) {
    if (i % per_iteration == 0) ops.iteration(int(i / per_iteration) + 1);
    const Edge e = random_edge(ops.mesh(), rng);
    if (e.is_null()) break;
    const auto kind = rng() % 10;
    const std::string why = "random #" + std::to_string(i + 1);
    if (kind < 4)
      ops.flip(e, why);
    else if (kind < 7)
      ops.split(e, why);
    else
      ops.collapse(e, why);
  }
}

// Test-only: never returns, but calls ops, so the cancel flag stops it.
void never_ends(Ops& ops, const Parameters&) {
  std::mt19937_64 rng(1);
  ops.phase("never ends");
  for (;;) {
    const Edge e = random_edge(ops.mesh(), rng);
    if (!e.is_null()) ops.flip(e, "forever");
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // keeps the journal small
  }
}

// Test-only: a student function that throws after some good operations.
void throws_after(Ops& ops, const Parameters& p) {
  std::mt19937_64 rng(7);
  ops.phase("throws after " + std::to_string(int(parameter(p, "count"))) + " flips");
  for (int i = 0; i < int(parameter(p, "count")); ++i) {
    const Edge e = random_edge(ops.mesh(), rng);
    if (!e.is_null()) ops.flip(e, "before the throw");
  }
  throw InvalidInput("throws_after: the algorithm threw on purpose");
}

std::vector<Algorithm> make_algorithms() {
  std::vector<Algorithm> list;
  list.push_back({"random_local_operations",
                  "Random flips (40%), splits (30%) and collapses (30%) of random edges.",
                  {{"count", 500, 1, 1e6, true, "operations attempted"},
                   {"seed", 1, 0, 1e9, true, "random seed"},
                   {"per_iteration", 50, 1, 1e6, true, "operations per iteration marker"}},
                  true,
                  false,
                  random_local_operations});
  list.push_back(
      {"never_ends", "Test: flips forever until cancelled.", {}, false, true, never_ends});
  list.push_back({"throws_after",
                  "Test: flips, then throws.",
                  {{"count", 20, 0, 1e6, true, "flips"}},
                  true,
                  true,
                  throws_after});
  return list;
}

}  // namespace

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> list = make_algorithms();
  return list;
}

const Algorithm& algorithm_named(std::string_view name) {
  std::string known;
  for (const Algorithm& a : algorithms()) {
    if (a.name == name) return a;
    known += (known.empty() ? "" : ", ") + a.name;
  }
  throw InvalidInput("unknown algorithm '" + std::string(name) + "' (known: " + known + ")");
}

double parameter(const Parameters& parameters, std::string_view name) {
  for (const Parameter& p : parameters) {
    if (p.name == name) return p.value;
  }
  throw InvalidInput("unknown parameter '" + std::string(name) + "'");
}

void set_parameter(Parameters& parameters, std::string_view name, std::string_view value) {
  for (Parameter& p : parameters) {
    if (p.name != name) continue;
    double x = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
    if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(x)) {
      throw InvalidInput("parameter " + std::string(name) + ": '" + std::string(value) +
                         "' is not a number");
    }
    x = std::clamp(x, p.min, p.max);
    p.value = p.integer ? std::round(x) : x;
    return;
  }
  throw InvalidInput("unknown parameter '" + std::string(name) + "'");
}

}  // namespace dgp::viewer
