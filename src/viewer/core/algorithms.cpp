#include "viewer/core/algorithms.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <thread>

#include "assignment/functions.h"
#include "mesh/errors.h"

namespace dgp::viewer {
namespace {

#define DGP_RANDOM_OPS_OPTIONS(X)                        \
  X(int, count, 500, 1, 1000000, "operations attempted") \
  X(int, seed, 1, 0, 1000000000, "random seed")          \
  X(int, per_iteration, 50, 1, 1000000, "operations per iteration marker")
DGP_OPTIONS(RandomOpsOptions, DGP_RANDOM_OPS_OPTIONS)

#define DGP_THROWS_AFTER_OPTIONS(X) X(int, count, 20, 0, 1000000, "flips")
DGP_OPTIONS(ThrowsAfterOptions, DGP_THROWS_AFTER_OPTIONS)

struct NoOptions {
  template <class Self, class Visit>
  static void for_each_option(Self&, Visit&&) {}
};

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
// operations: a demonstration of stepping that needs only A1.
void random_local_operations(Ops& ops, const RandomOpsOptions& o) {
  const auto per_iteration = std::size_t(o.per_iteration);
  std::mt19937_64 rng(std::uint64_t(o.seed));
  ops.phase("random local operations (seed " + std::to_string(o.seed) + ")");
  for (std::size_t i = 0; i < std::size_t(o.count); ++i) {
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
void never_ends(Ops& ops, const NoOptions&) {
  std::mt19937_64 rng(1);
  ops.phase("never ends");
  for (;;) {
    const Edge e = random_edge(ops.mesh(), rng);
    if (!e.is_null()) ops.flip(e, "forever");
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // keeps the journal small
  }
}

// Test-only: a student function that throws after some good operations.
void throws_after(Ops& ops, const ThrowsAfterOptions& o) {
  std::mt19937_64 rng(7);
  ops.phase("throws after " + std::to_string(o.count) + " flips");
  for (int i = 0; i < o.count; ++i) {
    const Edge e = random_edge(ops.mesh(), rng);
    if (!e.is_null()) ops.flip(e, "before the throw");
  }
  throw InvalidInput("throws_after: the algorithm threw on purpose");
}

// One of the viewer's own algorithms: the same on every track, its options from a struct.
template <class Options>
Algorithm own(std::string name, std::string description, bool deterministic, bool test_only,
              void (*function)(Ops&, const Options&)) {
  return {std::move(name),
          std::move(description),
          parameters_of(options_schema<Options>()),
          deterministic,
          test_only,
          [function](const Track&, Ops& ops, std::span<const std::string> settings) {
            function(ops, make_options<Options>(settings));
          }};
}

std::vector<Algorithm> make_algorithms() {
  std::vector<Algorithm> list;
  list.push_back(own("random_local_operations",
                     "Random flips (40%), splits (30%) and collapses (30%) of random edges.", true,
                     false, &random_local_operations));
  for (const FunctionInfo& info : assignment_functions()) {
    if (info.kind != FunctionKind::Algorithm) continue;
    list.push_back({std::string(info.name), "Handout " + std::string(info.section) + ".",
                    parameters_of(info.options()), true, false,
                    [&info](const Track& track, Ops& ops, std::span<const std::string> settings) {
                      info.run(track, ops, settings);
                    }});
  }
  list.push_back(
      own("never_ends", "Test: flips forever until cancelled.", false, true, &never_ends));
  list.push_back(own("throws_after", "Test: flips, then throws.", true, true, &throws_after));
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

Parameters parameters_of(const std::vector<OptionInfo>& schema) {
  Parameters parameters;
  for (const OptionInfo& option : schema) parameters.push_back({option, option.default_value});
  return parameters;
}

std::vector<std::string> settings_of(const Parameters& parameters) {
  std::vector<std::string> settings;
  for (const Parameter& p : parameters) settings.push_back(std::string(p.name()) + "=" + p.value);
  return settings;
}

const Parameter& parameter(const Parameters& parameters, std::string_view name) {
  for (const Parameter& p : parameters)
    if (p.name() == name) return p;
  throw InvalidInput("unknown parameter '" + std::string(name) + "'");
}

void set_parameter(Parameters& parameters, std::string_view name, std::string_view value) {
  for (Parameter& p : parameters) {
    if (p.name() != name) continue;
    p.value = canonical_value(p.option.spec, value);
    return;
  }
  std::string known;
  for (const Parameter& p : parameters)
    known += (known.empty() ? "" : ", ") + std::string(p.name());
  throw InvalidInput("unknown parameter '" + std::string(name) +
                     "' (parameters: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace dgp::viewer
