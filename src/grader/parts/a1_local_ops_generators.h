#pragma once
// Part A1's operation generators for its catalog and its expected results: operation
// choosers and seeded random operation sequences (a1_local_ops_generators.cpp).

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "assignment/track.h"
#include "grader/parts/a1_local_ops.h"
#include "mesh/mesh.h"

namespace dgp::grader {

// Operation choosers: `op` on the edge (or the face left of the halfedge) that satisfies
// `accept`, picked by `seed` among all that do. \throw InvalidInput when none does.
OperationSpec edge_operation(LocalOp op, const Mesh& mesh, std::uint64_t seed,
                             const std::function<bool(Edge)>& accept);
OperationSpec face_operation(LocalOp op, const Mesh& mesh, std::uint64_t seed,
                             const std::function<bool(Halfedge)>& accept);
// The operation on the halfedge between the vertices at soup indices a and b of `mesh`.
OperationSpec operation_between(LocalOp op, const Mesh& mesh, Index a, Index b);

// Draws `sequence.count` operations on `input` by running them on a copy with `track`
// (the reference): each addresses an element that exists when it runs.
std::vector<OperationSpec> random_operations(const Mesh& input, const RandomSequence& sequence,
                                             std::uint64_t seed, const Track& track);

// The extrude offset for face f: a tenth of its mean edge length along its normal.
glm::dvec3 extrude_offset(Face f);

}  // namespace dgp::grader
