#pragma once
// Shared by the A1 local-operation tests (local_ops_test.cpp, local_ops_random_test.cpp):
// the track under test, a bit-for-bit snapshot of a mesh, counts, and validity checks.

#include <algorithm>
#include <cstring>
#include <ostream>
#include <vector>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "assignment/track.h"
#include "mesh/validate.h"
#include "track_fixture.h"

namespace dgp::test {

// The track under test (track_fixture.h).
inline const Track& ops() { return track_under_test(); }

// --- checks ---

// The raw image of a mesh: every record, every position's bits, every slot count.
struct Snapshot {
  std::vector<HalfedgeRecord> halfedges;
  std::vector<Index> vertex_halfedge, face_halfedge;
  std::vector<unsigned char> position_bytes;
  std::size_t live[3];
  explicit Snapshot(const Mesh& m) : live{m.n_vertices(), m.n_edges(), m.n_faces()} {
    for (Index h = 0; h < m.halfedge_slots(); ++h) halfedges.push_back(m.halfedge_record(h));
    for (Index v = 0; v < m.vertex_slots(); ++v) vertex_halfedge.push_back(m.vertex_halfedge(v));
    for (Index f = 0; f < m.face_slots(); ++f) face_halfedge.push_back(m.face_halfedge(f));
    position_bytes.resize(m.positions().size() * sizeof(glm::dvec3));
    if (!position_bytes.empty())
      std::memcpy(position_bytes.data(), m.positions().data(), position_bytes.size());
  }
  bool operator==(const Snapshot& o) const {
    return halfedges == o.halfedges && vertex_halfedge == o.vertex_halfedge &&
           face_halfedge == o.face_halfedge && position_bytes == o.position_bytes &&
           std::equal(live, live + 3, o.live);
  }
};

struct Counts {
  long v, e, f;
  bool operator==(const Counts&) const = default;
};
inline std::ostream& operator<<(std::ostream& os, const Counts& c) {
  return os << "V" << c.v << " E" << c.e << " F" << c.f;
}
inline Counts counts(const Mesh& m) {
  return {long(m.n_vertices()), long(m.n_edges()), long(m.n_faces())};
}
inline Counts operator+(Counts a, Counts d) { return {a.v + d.v, a.e + d.e, a.f + d.f}; }

inline void require_valid(const Mesh& m) {
  const ValidationReport report = validate(m);
  INFO(report.summary());
  REQUIRE(report.ok());
}

// Runs a refused operation and checks the mesh did not change, bit for bit.
template <class Operation>
void require_refused(Mesh& m, Operation op) {
  const Snapshot before(m);
  const auto result = op();
  CHECK_FALSE(result.has_value());
  CHECK(Snapshot(m) == before);
}

inline bool near(const glm::dvec3& p, const glm::dvec3& q) { return glm::length(p - q) < 1e-12; }

}  // namespace dgp::test
