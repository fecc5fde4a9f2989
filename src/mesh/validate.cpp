// validate(): the whole-mesh connectivity check. A valid mesh is confirmed by the fast
// predicate (validate_fast.cpp); otherwise the full check below lists every violation:
// linear passes over the raw arrays, with a byte per halfedge marking the face cycles and
// vertex fans already walked. The marks find halfedges no face cycle or fan reaches (a
// second fan at a vertex, a halfedge that names a face but is not on its cycle) and keep
// every walk from being repeated.
#include "mesh/validate.h"

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/validate_detail.h"

namespace dgp {

const char* invariant_name(Invariant invariant) {
  switch (invariant) {
    case Invariant::IndexRange: return "index-range";
    case Invariant::ErasedReference: return "erased-reference";
    case Invariant::TwinErased: return "twin-erased";
    case Invariant::NextPrev: return "next-prev";
    case Invariant::NextCycle: return "next-cycle";
    case Invariant::FaceDegree: return "face-degree";
    case Invariant::FaceCycle: return "face-cycle";
    case Invariant::FaceHalfedge: return "face-halfedge";
    case Invariant::FaceSimple: return "face-simple";
    case Invariant::HalfedgeOrigin: return "halfedge-origin";
    case Invariant::VertexHalfedge: return "vertex-halfedge";
    case Invariant::VertexFan: return "vertex-fan";
    case Invariant::BoundaryGap: return "boundary-gap";
    case Invariant::BoundaryHalfedge: return "boundary-halfedge";
    case Invariant::BoundaryLoop: return "boundary-loop";
    case Invariant::IsolatedVertex: return "isolated-vertex";
    case Invariant::DuplicateEdge: return "duplicate-edge";
    case Invariant::FinitePosition: return "finite-position";
    case Invariant::ZeroAreaFace: return "zero-area-face";
    case Invariant::FoldedFaces: return "folded-faces";
  }
  return "unknown-invariant";
}

std::string Violation::to_string() const {
  return element_name(kind, index) + ": " + invariant_name(invariant) + ": " + explanation;
}

std::size_t ValidationReport::errors() const {
  std::size_t n = 0;
  for (const Violation& v : violations) n += v.severity == Severity::Error;
  return n;
}

// With max_violations = 0 nothing is listed; a non-zero total then counts as not ok, since
// the severity of what was not listed is unknown.
bool ValidationReport::ok() const { return errors() == 0 && !(violations.empty() && total > 0); }

std::string ValidationReport::summary() const {
  std::string out;
  for (const Violation& v : violations) out += v.to_string() + "\n";
  if (total > violations.size())
    out += "... and " + std::to_string(total - violations.size()) + " more\n";
  return out;
}

namespace {

constexpr std::uint8_t kOnCycle = 1;  // halfedge marks
constexpr std::uint8_t kOnFan = 2;
constexpr std::uint8_t kHasOutgoing = 1;  // vertex flags
constexpr std::uint8_t kFanClosed = 2;
constexpr std::uint8_t kFanReported = 4;

class WholeMesh {
 public:
  WholeMesh(const Mesh& mesh, const ValidateOptions& options, ValidationReport& report)
      : mesh_(mesh),
        checker_(mesh, options, report, /*is_local=*/false),
        halfedge_marks_(mesh.halfedge_slots(), 0),
        vertex_flags_(mesh.vertex_slots(), 0),
        face_closed_(mesh.face_slots(), 0) {}

  void run() {
    check_halfedges();
    check_faces();
    check_leftover_cycles();
    check_vertices();
    check_fan_coverage();
  }

 private:
  void check_halfedges();
  void check_faces();
  void check_leftover_cycles();
  void walk_boundary(Index start);
  void check_vertices();
  void check_fan_coverage();
  std::string name(ElementKind kind, Index i) const { return detail::ref_name(mesh_, kind, i); }

  const Mesh& mesh_;
  detail::Checker checker_;
  std::vector<std::uint8_t> halfedge_marks_;
  std::vector<std::uint8_t> vertex_flags_;
  std::vector<std::uint8_t> face_closed_;
  detail::Walk walk_;
};

void WholeMesh::check_halfedges() {
  const Index n = Index(mesh_.halfedge_slots());
  for (Index h = 0; h < n; ++h) {
    if (!checker_.is_live_halfedge(h)) continue;
    checker_.check_halfedge(h);
    const Index v = checker_.record(h).vertex;
    if (v < vertex_flags_.size()) vertex_flags_[v] |= kHasOutgoing;
  }
}

void WholeMesh::check_faces() {
  const Index n = Index(mesh_.face_slots());
  for (Index f = 0; f < n; ++f) {
    if (!checker_.is_live_face(f)) continue;
    checker_.check_face(f, walk_);
    for (Index h : walk_.halfedges) halfedge_marks_[h] |= kOnCycle;
    face_closed_[f] = walk_.is_closed();
  }
}

// Halfedges no face walk reached: boundary loops, and halfedges that name a face whose
// (closed) cycle does not contain them.
void WholeMesh::check_leftover_cycles() {
  const Index n = Index(mesh_.halfedge_slots());
  for (Index h = 0; h < n; ++h) {
    if ((halfedge_marks_[h] & kOnCycle) || !checker_.is_live_halfedge(h)) continue;
    const Index f = checker_.record(h).face;
    if (f == kNoIndex) {
      walk_boundary(h);
    } else if (checker_.is_live_face(f) && face_closed_[f]) {
      checker_.reporter().add(ElementKind::Halfedge, h, Invariant::FaceCycle, [&] {
        return "face(" + element_name(ElementKind::Halfedge, h) +
               ") = " + element_name(ElementKind::Face, f) + " but it is not on the cycle of " +
               element_name(ElementKind::Face, f) + " (from " +
               element_name(ElementKind::Halfedge, mesh_.face_halfedge(f)) + ")";
      });
    }
  }
}

// Follows a boundary loop from an unmarked start; each step marks a new halfedge, so all
// boundary walks together cost O(H).
void WholeMesh::walk_boundary(Index start) {
  Index cur = start;
  for (;;) {
    halfedge_marks_[cur] |= kOnCycle;
    const Index next = checker_.record(cur).next;
    if (next == start) return;
    // A step into a face is reported by the record check (boundary-loop) already.
    if (checker_.is_live_halfedge(next) && checker_.record(next).face != kNoIndex) return;
    if (!checker_.is_live_halfedge(next) || (halfedge_marks_[next] & kOnCycle)) {
      const bool is_live = checker_.is_live_halfedge(next);
      checker_.reporter().add(ElementKind::Halfedge, start, Invariant::NextCycle, [&] {
        return "following next along the boundary from " +
               element_name(ElementKind::Halfedge, start) + " does not return to it: " +
               (is_live ? "it runs into " + element_name(ElementKind::Halfedge, next) +
                              ", already on another loop or reached twice"
                        : "next(" + element_name(ElementKind::Halfedge, cur) + ") = " +
                              name(ElementKind::Halfedge, next) + " is not a live halfedge");
      });
      return;
    }
    cur = next;
  }
}

void WholeMesh::check_vertices() {
  const Index n = Index(mesh_.vertex_slots());
  for (Index v = 0; v < n; ++v) {
    if (!checker_.is_live_vertex(v)) continue;
    checker_.check_vertex(v, vertex_flags_[v] & kHasOutgoing, walk_);
    for (Index h : walk_.halfedges) halfedge_marks_[h] |= kOnFan;
    if (walk_.is_closed()) vertex_flags_[v] |= kFanClosed;
  }
}

// A halfedge that starts at v but is missing from v's closed fan: v joins several fans
// (an hourglass). Reported once per vertex.
void WholeMesh::check_fan_coverage() {
  const Index n = Index(mesh_.halfedge_slots());
  for (Index h = 0; h < n; ++h) {
    if ((halfedge_marks_[h] & kOnFan) || !checker_.is_live_halfedge(h)) continue;
    const Index v = checker_.record(h).vertex;
    if (v >= vertex_flags_.size() || (vertex_flags_[v] & (kFanClosed | kFanReported)) != kFanClosed)
      continue;
    vertex_flags_[v] |= kFanReported;
    checker_.reporter().add(ElementKind::Vertex, v, Invariant::VertexFan, [&] {
      return element_name(ElementKind::Halfedge, h) + " starts at " +
             element_name(ElementKind::Vertex, v) + " but the fan around it from " +
             element_name(ElementKind::Halfedge, mesh_.vertex_halfedge(v)) +
             " does not reach it (several fans meet at " + element_name(ElementKind::Vertex, v) +
             ")";
    });
  }
}

}  // namespace

ValidationReport validate(const Mesh& mesh, const ValidateOptions& options) {
  ValidationReport report;
  if (detail::is_valid_fast(mesh, options)) return report;
  WholeMesh(mesh, options, report).run();
  return report;
}

}  // namespace dgp
