#pragma once
// Shorthands for defining catalog entries (parts/*_catalog.cpp, reference/grading/*.cpp)
// that every part may use; a part's own are in its headers (parts/P.h or parts/P_catalog.h).

#include <string>
#include <utility>

#include "grader/catalog.h"
#include "grader/generators.h"

namespace dgp::grader::entries {

using MeshMaker = std::function<Mesh(std::uint64_t seed)>;

// A mesh maker that ignores the seed, or jitters with it.
inline MeshMaker fixed(std::function<Mesh()> make) {
  return [make = std::move(make)](std::uint64_t) { return make(); };
}
inline MeshMaker jittered_by_seed(std::function<Mesh()> make, double fraction = 0.2) {
  return [make = std::move(make), fraction](std::uint64_t seed) {
    return jittered(make(), fraction, seed);
  };
}

}  // namespace dgp::grader::entries
