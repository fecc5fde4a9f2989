#pragma once
// Meshes shared by the benchmarks of one dataset, built on first use and checked against
// each other once (same counts, same traversal sums, a valid mesh), so a benchmark never
// times a mesh that is wrong.

#include <memory>
#include <string>

#include "datasets.h"
#include "mesh/mesh.h"
#include "openmesh_side.h"

namespace dgp::bench {

struct Fixture {
  const Dataset* data = nullptr;
  std::string error;  // non-empty when building or cross-checking failed
  Mesh ours;
  OmMesh openmesh;  // no status attributes
  // Before garbage collection: the same vertices deleted on both sides.
  bool has_deleted = false;
  Mesh ours_deleted;
  OmMesh openmesh_deleted;  // with status attributes
  std::size_t deleted_faces = 0;
};

// The fixture of `data` with ours and openmesh built and cross-checked.
Fixture& fixture(const Dataset& data);

// The same fixture with the garbage-collection inputs prepared and cross-checked.
Fixture& fixture_with_deletions(const Dataset& data);

// Heap bytes in use now (glibc mallinfo2: arena plus mmapped blocks) [O(1)].
std::size_t heap_in_use();

}  // namespace dgp::bench
