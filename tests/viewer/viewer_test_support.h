#pragma once
// Helpers shared by the viewer's core tests.

#include <optional>

#include "assignment/track.h"
#include "mesh/compare.h"
#include "mesh/mesh.h"

namespace dgp::viewer::test {

// Record-for-record equality (slot counts, connectivity, positions).
inline bool same_records(const Mesh& a, const Mesh& b) { return identical_records(a, b); }

// A flip that breaks the next-cycle (h.next = h): what a buggy student flip might do.
inline std::optional<Edge> broken_flip(Mesh&, Edge e) {
  e.halfedge().set_next(e.halfedge());
  return e;
}

// The reference track with the broken flip.
inline const Track& broken_track() {
  static const Track track = [] {
    Track t = reference_track();
    t.name = "broken";
    t.flip_edge = &broken_flip;
    return t;
  }();
  return track;
}

}  // namespace dgp::viewer::test
