// validate_local(): the checks of validate() on a region and its one-ring, at a cost
// proportional to that neighbourhood (sorted small vectors, no array of mesh size).
// validate_geometry(): the geometric tier, as warnings.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "mesh/validate.h"
#include "mesh/validate_detail.h"

namespace dgp {
namespace {

constexpr ElementKind kV = ElementKind::Vertex;
constexpr ElementKind kH = ElementKind::Halfedge;
constexpr ElementKind kF = ElementKind::Face;

void sort_unique(std::vector<Index>& ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

bool contains(const std::vector<Index>& sorted, Index id) {
  return std::binary_search(sorted.begin(), sorted.end(), id);
}

// The walked orbit (face cycle or vertex fan) of one checked element: a sorted slice of
// LocalCheck::orbit_halfedges_, for lookups.
struct Orbit {
  bool is_closed = false;
  std::size_t begin = 0, end = 0;
};

class LocalCheck {
 public:
  LocalCheck(const Mesh& mesh, const ValidateOptions& options, ValidationReport& report)
      : mesh_(mesh), checker_(mesh, options, report, /*is_local=*/true) {}

  void run(const LocalRegion& region) {
    add_seeds(region);
    expand();
    check_elements();
    check_membership();
  }

 private:
  bool in_range(ElementKind kind, Index i, std::size_t slots);
  void add_seeds(const LocalRegion& region);
  void expand();
  void add_halfedge_pair(Index h);
  void add_fan(Index v);
  void check_elements();
  void check_membership();
  Orbit orbit_of(const detail::Walk& walk);
  bool on_orbit(const Orbit& orbit, Index h) const {
    return std::binary_search(orbit_halfedges_.begin() + std::ptrdiff_t(orbit.begin),
                              orbit_halfedges_.begin() + std::ptrdiff_t(orbit.end), h);
  }

  const Mesh& mesh_;
  detail::Checker checker_;
  std::vector<Index> seed_vertices_, halfedges_, vertices_, faces_;
  std::vector<Orbit> cycles_, fans_;  // parallel to faces_ and vertices_
  std::vector<Index> orbit_halfedges_;
  detail::Walk walk_;
};

// A region naming an element the mesh does not have is itself a finding, not a crash.
bool LocalCheck::in_range(ElementKind kind, Index i, std::size_t slots) {
  if (i < slots) return true;
  checker_.reporter().add(kind, i, Invariant::IndexRange, [&] {
    return element_name(kind, i) + " is not in the mesh (" + std::to_string(slots) + " " +
           kind_name(kind) + " slots)";
  });
  return false;
}

void LocalCheck::add_seeds(const LocalRegion& region) {
  for (Index v : region.vertices)
    if (in_range(kV, v, mesh_.vertex_slots()) && checker_.is_live_vertex(v))
      seed_vertices_.push_back(v);
  for (Index h : region.halfedges)
    if (in_range(kH, h, mesh_.halfedge_slots())) add_halfedge_pair(h);
  for (Index e : region.edges)
    if (in_range(ElementKind::Edge, e, mesh_.edge_slots())) add_halfedge_pair(2 * e);
  for (Index f : region.faces)
    if (in_range(kF, f, mesh_.face_slots()) && checker_.is_live_face(f)) faces_.push_back(f);
  sort_unique(seed_vertices_);
  vertices_ = seed_vertices_;
}

void LocalCheck::add_halfedge_pair(Index h) {
  halfedges_.push_back(h);
  halfedges_.push_back(h ^ 1);
}

// One ring: the fans of the region's vertices, the next/prev and faces of the region's
// halfedges (erased ones too), the cycles of all those faces, the origins of every halfedge
// gathered, and the fans of those origins (so that a record that points into the region is seen
// too).
void LocalCheck::expand() {
  for (Index v : seed_vertices_) add_fan(v);
  const std::size_t n = halfedges_.size();
  for (std::size_t i = 0; i < n; ++i) {
    // An erased halfedge keeps its old next, prev and face: the neighbours that may still
    // point at it.
    const Index h = halfedges_[i];
    const HalfedgeRecord& r = checker_.record(h);
    for (Index g : {r.next, r.prev})
      if (checker_.is_live_halfedge(g)) halfedges_.push_back(g);
    if (checker_.is_live_face(r.face)) faces_.push_back(r.face);
  }
  sort_unique(faces_);
  for (Index f : faces_) {
    const Index fh = mesh_.face_halfedge(f);
    if (!checker_.is_live_halfedge(fh) || checker_.record(fh).face != f) continue;
    checker_.walk_cycle(fh, f, walk_);
    for (Index h : walk_.halfedges) add_halfedge_pair(h);
  }
  sort_unique(halfedges_);
  for (Index h : halfedges_)
    if (checker_.is_live_halfedge(h) && checker_.is_live_vertex(checker_.record(h).vertex))
      vertices_.push_back(checker_.record(h).vertex);
  sort_unique(vertices_);
  for (Index v : vertices_)
    if (!contains(seed_vertices_, v)) add_fan(v);
  sort_unique(halfedges_);
}

// Gathers v's fan; when it does not close, also the part reachable the other way round.
void LocalCheck::add_fan(Index v) {
  if (!checker_.has_fan_start(v)) return;
  checker_.walk_fan(v, mesh_.vertex_halfedge(v), walk_);
  for (Index h : walk_.halfedges) add_halfedge_pair(h);
  if (walk_.is_closed()) return;
  checker_.walk_fan_backward(v, mesh_.vertex_halfedge(v), walk_);
  for (Index h : walk_.halfedges) add_halfedge_pair(h);
}

Orbit LocalCheck::orbit_of(const detail::Walk& walk) {
  const std::size_t begin = orbit_halfedges_.size();
  orbit_halfedges_.insert(orbit_halfedges_.end(), walk.halfedges.begin(), walk.halfedges.end());
  std::sort(orbit_halfedges_.begin() + std::ptrdiff_t(begin), orbit_halfedges_.end());
  return {walk.is_closed(), begin, orbit_halfedges_.size()};
}

void LocalCheck::check_elements() {
  std::vector<Index> origins;
  for (Index h : halfedges_) {
    if (!checker_.is_live_halfedge(h)) continue;
    checker_.check_halfedge(h);
    origins.push_back(checker_.record(h).vertex);
  }
  sort_unique(origins);
  for (Index f : faces_) {
    checker_.check_face(f, walk_);
    cycles_.push_back(orbit_of(walk_));
  }
  for (Index v : vertices_) {
    checker_.check_vertex(v, contains(origins, v), walk_);
    fans_.push_back(orbit_of(walk_));
  }
}

// Halfedges of the neighbourhood that name a checked face or vertex but are missing from
// its closed cycle or fan (the local form of the whole-mesh coverage passes).
void LocalCheck::check_membership() {
  std::vector<Index> fan_reported;
  for (Index h : halfedges_) {
    if (!checker_.is_live_halfedge(h)) continue;
    const HalfedgeRecord& r = checker_.record(h);
    const auto f = std::lower_bound(faces_.begin(), faces_.end(), r.face);
    if (f != faces_.end() && *f == r.face) {
      const Orbit& cycle = cycles_[std::size_t(f - faces_.begin())];
      if (cycle.is_closed && !on_orbit(cycle, h)) {
        checker_.reporter().add(kH, h, Invariant::FaceCycle, [&] {
          return "face(" + element_name(kH, h) + ") = " + element_name(kF, r.face) +
                 " but it is not on the cycle of " + element_name(kF, r.face);
        });
      }
    }
    const auto v = std::lower_bound(vertices_.begin(), vertices_.end(), r.vertex);
    if (v == vertices_.end() || *v != r.vertex || contains(fan_reported, r.vertex)) continue;
    const Orbit& fan = fans_[std::size_t(v - vertices_.begin())];
    if (!fan.is_closed || on_orbit(fan, h)) continue;
    fan_reported.insert(std::upper_bound(fan_reported.begin(), fan_reported.end(), r.vertex),
                        r.vertex);
    checker_.reporter().add(kV, r.vertex, Invariant::VertexFan, [&] {
      return element_name(kH, h) + " starts at " + element_name(kV, r.vertex) +
             " but the fan around it does not reach it (several fans meet at " +
             element_name(kV, r.vertex) + ")";
    });
  }
}

// --- geometry ---

class GeometryCheck {
 public:
  GeometryCheck(const Mesh& mesh, const GeometryOptions& options, ValidationReport& report)
      : mesh_(mesh),
        options_(options),
        checker_(mesh, walk_options_, scratch_, /*is_local=*/false),
        reporter_(report, options.max_violations) {}

  void run() {
    const double mean = mean_edge_length();
    face_normals(options_.min_area * mean * mean);
    folds();
  }

 private:
  bool has_position(Index v) const {
    if (!checker_.is_live_vertex(v)) return false;
    const glm::dvec3& p = mesh_.vertex_position(v);
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }
  double mean_edge_length() const;
  bool newell(Index f, glm::dvec3& sum);
  void face_normals(double min_area);
  void folds();

  const Mesh& mesh_;
  const GeometryOptions& options_;
  ValidateOptions walk_options_;
  ValidationReport scratch_;  // the checker is used for its safe walks only
  detail::Checker checker_;
  detail::Reporter reporter_;
  detail::Walk walk_;
  std::vector<glm::dvec3> normals_;  // unit, or zero for a degenerate or broken face
};

double GeometryCheck::mean_edge_length() const {
  double sum = 0;
  std::size_t n = 0;
  for (Index h = 0; h < mesh_.halfedge_slots(); h += 2) {
    const Index a = mesh_.halfedge_record(h).vertex, b = mesh_.halfedge_record(h + 1).vertex;
    if (!has_position(a) || !has_position(b)) continue;
    sum += glm::length(mesh_.vertex_position(a) - mesh_.vertex_position(b));
    ++n;
  }
  return n == 0 ? 0.0 : sum / double(n);
}

// Newell's vector of f's cycle (twice the area vector); false if the cycle or a position is
// broken, so that geometry is only judged on faces whose connectivity holds.
bool GeometryCheck::newell(Index f, glm::dvec3& sum) {
  const Index fh = mesh_.face_halfedge(f);
  if (!checker_.is_live_halfedge(fh) || checker_.record(fh).face != f) return false;
  checker_.walk_cycle(fh, f, walk_);
  if (!walk_.is_closed()) return false;
  sum = glm::dvec3(0.0);
  const std::size_t n = walk_.halfedges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Index a = checker_.record(walk_.halfedges[i]).vertex;
    const Index b = checker_.record(walk_.halfedges[(i + 1) % n]).vertex;
    if (!has_position(a) || !has_position(b)) return false;
    sum += glm::cross(mesh_.vertex_position(a), mesh_.vertex_position(b));
  }
  return true;
}

void GeometryCheck::face_normals(double min_area) {
  normals_.assign(mesh_.face_slots(), glm::dvec3(0.0));
  for (Index f = 0; f < mesh_.face_slots(); ++f) {
    glm::dvec3 sum;
    if (!checker_.is_live_face(f) || !newell(f, sum)) continue;
    const double area = 0.5 * glm::length(sum);
    if (area > 0) normals_[f] = sum / (2 * area);
    if (area > min_area) continue;
    reporter_.add(
        kF, f, Invariant::ZeroAreaFace,
        [&] {
          return element_name(kF, f) + " has area " + detail::format_number(area) + " (at most " +
                 detail::format_number(min_area) + ", i.e. " +
                 detail::format_number(options_.min_area) + " of the squared mean edge length)";
        },
        Severity::Warning);
  }
}

void GeometryCheck::folds() {
  const double limit = options_.fold_angle_degrees;
  const double cos_limit = std::cos(glm::radians(limit));  // angle > limit <=> cos < cos_limit
  for (Index e = 0; e < mesh_.edge_slots(); ++e) {
    const Index f = mesh_.halfedge_record(2 * e).face, g = mesh_.halfedge_record(2 * e + 1).face;
    if (!checker_.is_live_halfedge(2 * e) || f >= normals_.size() || g >= normals_.size()) continue;
    const glm::dvec3 &n = normals_[f], &m = normals_[g];
    if (n == glm::dvec3(0.0) || m == glm::dvec3(0.0)) continue;
    const double cos_angle = std::clamp(glm::dot(n, m), -1.0, 1.0);
    if (cos_angle >= cos_limit) continue;
    const double angle = glm::degrees(std::acos(cos_angle));
    reporter_.add(
        ElementKind::Edge, e, Invariant::FoldedFaces,
        [&] {
          return element_name(kF, f) + " and " + element_name(kF, g) + " meet at " +
                 element_name(ElementKind::Edge, e) + " with normals " +
                 detail::format_number(angle) + " degrees apart (more than " +
                 detail::format_number(limit) + "): folded";
        },
        Severity::Warning);
  }
}

}  // namespace

ValidationReport validate_local(const Mesh& mesh, const LocalRegion& region,
                                const ValidateOptions& options) {
  ValidationReport report;
  LocalCheck(mesh, options, report).run(region);
  return report;
}

ValidationReport validate_geometry(const Mesh& mesh, const GeometryOptions& options) {
  ValidationReport report;
  GeometryCheck(mesh, options, report).run();
  return report;
}

}  // namespace dgp
