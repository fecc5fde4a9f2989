#pragma once
// The runner's single operation: finding the addressed edge or face by position, calling
// the local operation through Ops, and turning whatever happens into an Outcome.

#include <optional>

#include "assignment/ops.h"
#include "grader/parts/a1_local_ops.h"

namespace dgp::grader {

// The live vertex nearest to p, if within `tolerance` [O(V)].
std::optional<Index> locate_vertex(const Mesh& mesh, const glm::dvec3& p, double tolerance);

// The halfedge from the vertex at `from` to the vertex at `to`, walking raw records with
// bounds checks (the mesh may be broken); nullopt, with `why` set, when there is none.
std::optional<Index> locate_halfedge(const Mesh& mesh, const glm::dvec3& from, const glm::dvec3& to,
                                     double tolerance, std::string& why);

// Applies the operation's handle choices, finds the halfedge it addresses and, for a face
// operation, makes it the face's halfedge (the only writes the runner makes itself).
// nullopt, with `why` set, when a halfedge, the edge or the face is not there.
std::optional<Index> address_operation(Mesh& mesh, const OperationSpec& op, double tolerance,
                                       std::string& why);

// Positions identifying element (kind, index): a vertex's, an edge's endpoints, a face's
// corners (at most 1000); empty when the index is out of range or erased.
std::vector<glm::dvec3> element_positions(const Mesh& mesh, ElementKind kind, Index index);

// The operation on the element halfedge h addresses (address_operation), by its name
// through ops.apply(); an extrude's new ring then moves by op.offset (ops.move). \throw
// what Ops throws (OpsStopped, the track's exceptions).
std::optional<ElementRef> apply_operation(Ops& ops, const OperationSpec& op, Index h);

// Runs one operation, addressed within `locate_tolerance`, through ops.apply() (checked
// when `ops` is); `number` (from 1) names it in messages. Never throws.
Outcome run_operation(Ops& ops, Mesh& mesh, const OperationSpec& op, double locate_tolerance,
                      std::size_t number);

}  // namespace dgp::grader
