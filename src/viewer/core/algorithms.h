#pragma once
// The algorithms the viewer can step through. Each runs through Ops, so every local
// operation becomes a journal step on the worker thread. As assignment issues add
// algorithms to src/assignment, they get a row in algorithms() (algorithms.cpp).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/ops.h"

namespace dgp::viewer {

struct Parameter {
  std::string name;  // "count"
  double value = 0;  // the default, then the chosen value
  double min = 0, max = 1;
  bool integer = true;
  std::string help;
};
using Parameters = std::vector<Parameter>;

struct Algorithm {
  std::string name;  // "random_local_operations"
  std::string description;
  Parameters parameters;
  // Same input, track and parameters give the same steps: side-by-side runs can then be
  // compared step by step.
  bool deterministic = true;
  bool test_only = false;  // listed in scripts, hidden from the panel
  std::function<void(Ops&, const Parameters&)> run;
};

// Every algorithm, in panel order (a constant table) [O(1)].
const std::vector<Algorithm>& algorithms();
// \throw InvalidInput naming the known algorithms.
const Algorithm& algorithm_named(std::string_view name);
// The value of a parameter. \throw InvalidInput when there is none of that name.
double parameter(const Parameters& parameters, std::string_view name);
// Sets a parameter, clamped to its range (rounded when integer). \throw InvalidInput for an
// unknown name or a value that is not a number.
void set_parameter(Parameters& parameters, std::string_view name, std::string_view value);

}  // namespace dgp::viewer
