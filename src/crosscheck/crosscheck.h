#pragma once
// Reference-vs-OpenMesh cross-checks (DESIGN.md, "Cross-check with OpenMesh"). OpenMesh is
// an independent second opinion on the reference track; these functions need the
// reference side (dgp_reference) linked into the program, and throw InvalidInput from
// reference_track() otherwise.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "mesh/mesh.h"

namespace dgp {

struct CrosscheckReport {
  bool passed = true;
  std::size_t operations = 0;       // operations compared (applied or refused on both sides)
  std::size_t refusals_agreed = 0;  // operations both sides refused
  std::size_t excluded = 0;         // refusals by an [ours] rule, which OpenMesh allows
  std::size_t flips = 0, splits = 0, collapses = 0;  // operations applied on both sides
  std::string first_disagreement;                    // empty when passed
  // Self-intersecting face pairs (query::self_intersections) of the input and of ours at the
  // end, reported only: random flips and collapses may fold a surface through itself.
  std::size_t self_intersections_before = 0, self_intersections_after = 0;
};

// Rebuilds `mesh` in OpenMesh (PolyMesh, faces in our order) and back (OpenMesh -> soup ->
// mesh_from_soup), and checks V, E, F, the Euler characteristic and the number of boundary
// loops agree on all three, and the faces come back the same [O(V + H log H)].
CrosscheckReport crosscheck_rebuild(const Mesh& mesh);

struct LocalOpsOptions {
  std::size_t operations = 1000;   // random operations to attempt
  std::uint64_t seed = 1;          // std::mt19937_64 seed for the edges and operations
  std::size_t compare_every = 25;  // compare whole meshes after every this many (and at the end)
  // For the tests only: the first operation at or after this index that both sides would
  // apply is done on our side but skipped on OpenMesh's, so the check must fail.
  std::size_t skip_on_openmesh = std::numeric_limits<std::size_t>::max();
};

// Runs the same random sequence of flip, split and collapse on a triangle mesh in the
// reference and in OpenMesh's TriMesh, edges named by their vertex pair. Refusals must
// agree with is_flip_ok / is_collapse_ok, except collapse rule 5 [ours] (an edge of a
// tetrahedron), which is counted in `excluded`; faces (cyclic vertex sequences) must be
// the same and positions equal within 1e-12 of the bounding-box diagonal.
// Stops at the first disagreement. \throw InvalidInput for a non-triangle mesh
// [O(operations * (degree + (V + F log F) / compare_every))].
CrosscheckReport crosscheck_local_ops(const Mesh& mesh, const LocalOpsOptions& options = {});
CrosscheckReport crosscheck_local_ops(const Mesh& mesh, std::size_t operations, std::uint64_t seed);

// A copy of `mesh` with every face fan-triangulated by the reference's triangulate_face,
// or nullopt when it refuses a face (a polygon whose fan would duplicate an edge) [O(H)].
std::optional<Mesh> triangulated_copy(const Mesh& mesh);

}  // namespace dgp
