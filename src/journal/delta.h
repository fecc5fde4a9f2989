#pragma once
// Internal to the journal: reading and writing record images, and moving a mesh across a
// step. Shared by the writer (Journal) and the Readers.

#include <cstddef>
#include <optional>
#include <vector>

#include "journal/journal.h"

namespace dgp::detail {

// Moves `mesh` across one step: forward writes the after-images and ends at delta.after's
// sizes, backward writes the before-images and ends at delta.before's. Records written
// are added to `touched` when it is not null. [O(records in the delta + size change)]
void apply_delta(Mesh& mesh, const StepDelta& delta, bool forward, TouchedList* touched);

// Appends the before-image of every slot of `mesh` to `pending` (garbage collection
// rewrites every record) [O(mesh)].
void snapshot(PendingDelta& pending, const Mesh& mesh);

// The nearest step after (forward) or before `cursor` whose kind is `kind`, in a 1-based
// list of steps; the state reached is that step's number. [O(steps scanned)]
std::optional<std::size_t> find_step(const std::vector<StepPtr>& steps, std::size_t cursor,
                                     StepKind kind, bool forward);

inline HalfedgeRecord read_record(const Mesh& mesh, const RecordImage<HalfedgeRecord>& image) {
  return mesh.halfedge_record(image.index);
}
inline VertexRecord read_record(const Mesh& mesh, const RecordImage<VertexRecord>& image) {
  return {mesh.vertex_halfedge(image.index), mesh.vertex_position(image.index)};
}
inline Index read_record(const Mesh& mesh, const RecordImage<Index>& image) {
  return mesh.face_halfedge(image.index);
}

}  // namespace dgp::detail
