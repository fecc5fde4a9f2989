#pragma once
// The algorithms the viewer can step through: every algorithm of the assignment table
// (functions.h: A2's subdivision schemes, ...) and the viewer's own demonstrations and
// test helpers. Each runs through Ops, so every local operation becomes a journal step on
// the worker thread. Their parameters are options schemas (options.h), so the panel, the
// scripts and `dgp run` accept the same names, types, ranges and choices.

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/ops.h"
#include "assignment/options.h"

namespace dgp::viewer {

// One option of an algorithm and its current value, as text ("3", "0.5", "true", "loop").
struct Parameter {
  OptionInfo option;  // name, type, range, choices, help and default
  std::string value;
  std::string_view name() const { return option.spec.name; }
};
using Parameters = std::vector<Parameter>;

struct Algorithm {
  std::string name;  // "loop_subdivide", "random_local_operations"
  std::string description;
  Parameters parameters;  // the defaults
  // Same input, track and parameters give the same steps: side-by-side runs can then be
  // compared step by step.
  bool deterministic = true;
  bool test_only = false;  // listed in scripts, hidden from the panel
  // Runs the algorithm of `track` (the assignment's) on ops with "key=value" settings.
  std::function<void(const Track& track, Ops& ops, std::span<const std::string> settings)> run;
};

// Every algorithm, in panel order (a constant table) [O(1)].
const std::vector<Algorithm>& algorithms();
// \throw InvalidInput naming the known algorithms.
const Algorithm& algorithm_named(std::string_view name);
// The parameters as "key=value" settings, in order.
std::vector<std::string> settings_of(const Parameters& parameters);
// The parameter called `name`. \throw InvalidInput when there is none of that name.
const Parameter& parameter(const Parameters& parameters, std::string_view name);
// Sets a parameter from its text. \throw InvalidInput naming the option for an unknown
// name, a value of the wrong type, out of range or not one of the choices.
void set_parameter(Parameters& parameters, std::string_view name, std::string_view value);
// The parameters of a schema, at their defaults.
Parameters parameters_of(const std::vector<OptionInfo>& schema);

}  // namespace dgp::viewer
