// Check 3: one level at a time, the reference's Loop / Catmull-Clark beside OpenMesh's
// LoopT / CatmullClarkT on copies of the same mesh (subdivision_check.h says what differs).
#include "crosscheck/subdivision_check.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>  // CatmullClarkT.hh needs it first
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <glm/geometric.hpp>

#include "assignment/ops.h"
#include "assignment/track.h"
#include "crosscheck/bridge.h"
#include "crosscheck/face_sets.h"
#include "mesh/errors.h"
#include "mesh/geometry.h"
#include "query/self_intersection.h"

namespace dgp {
namespace {

// Double normals as well as points: LoopT sums positions through vector_cast<Normal>, so
// the bridge's float normals would round every Loop position to float (about 1e-9).
struct Traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OmTriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using OmPolyMesh = OpenMesh::PolyMesh_ArrayKernelT<Traits>;

// The mesh in OpenMesh, live vertices in index order then live faces in index order (as
// crosscheck::to_openmesh, for these traits); ours index -> OpenMesh index.
template <class OMesh>
std::vector<int> copy_to_openmesh(const Mesh& mesh, OMesh& om) {
  std::vector<int> om_of(mesh.vertex_slots(), -1);
  for (Vertex v : mesh.vertices()) {
    const glm::dvec3 p = v.position();
    om_of[v.index()] = om.add_vertex({p.x, p.y, p.z}).idx();
  }
  std::vector<OpenMesh::VertexHandle> corners;
  for (Face f : mesh.faces()) {
    corners.clear();
    for (Vertex v : f.vertices()) corners.push_back(OpenMesh::VertexHandle(om_of[v.index()]));
    if (!om.add_face(corners).is_valid())
      throw TopologyError("crosscheck_subdivision: OpenMesh refused " + to_string(f));
  }
  return om_of;
}

constexpr double kTolerance = 1e-9;  // of the bounding-box diagonal
constexpr int kNew = -1;             // label of a vertex the level created

// What a new vertex was born from: {0, a, b} for an edge's point (its two old neighbours,
// sorted), {1, a, b, c, ...} for a face's point (no old neighbour: the old vertices of its
// neighbours, i.e. of the face, sorted). Old vertices are named by OpenMesh index.
using Origin = std::vector<int>;

template <class Vertex, class Neighbours, class Label>
Origin origin_of(Vertex v, Neighbours neighbours, Label label) {
  Origin key{0};
  for (auto n : neighbours(v))
    if (label(n) != kNew) key.push_back(label(n));
  if (key.size() == 1) {
    key = {1};
    for (auto n : neighbours(v))
      for (auto m : neighbours(n))
        if (label(m) != kNew) key.push_back(label(m));
  }
  std::sort(key.begin() + 1, key.end());
  key.erase(std::unique(key.begin() + 1, key.end()), key.end());
  return key;
}

std::string describe(const Origin& key) {
  std::string text = key[0] == 0 ? "the point of old edge" : "the point of old face";
  for (std::size_t i = 1; i < key.size(); ++i) text += " " + std::to_string(key[i]);
  return text;
}

std::string format(const glm::dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.17g, %.17g, %.17g)", p.x, p.y, p.z);
  return text;
}

int max_valence(const Mesh& mesh) {
  int valence = 0;
  for (Vertex v : mesh.vertices()) valence = std::max(valence, v.degree());
  return valence;
}

template <class OMesh>
class Session {
 public:
  Session(const Mesh& mesh, const SubdivisionCheckOptions& options)
      : ours_(mesh), options_(options), old_om_(copy_to_openmesh(mesh, om_)) {}

  SubdivisionCheckReport run() {
    for (level_ = 1; level_ <= options_.levels && report_.passed; ++level_) compare_level();
    report_.vertices = ours_.n_vertices();
    report_.edges = ours_.n_edges();
    report_.faces = ours_.n_faces();
    if (report_.passed) report_.self_intersections_after = query::self_intersections(ours_).size();
    return report_;
  }

 private:
  OMesh& om() { return om_; }

  void compare_level() {
    diagonal_ = std::max(bounding_box(ours_).diagonal(), 1e-300);
    was_boundary_.assign(ours_.vertex_slots(), false);
    for (Vertex v : ours_.vertices()) was_boundary_[v.index()] = v.is_boundary();
    old_count_ = static_cast<int>(om().n_vertices());
    subdivide_ours();
    subdivide_openmesh();
    if (!same_counts() || !match() || !same_faces()) return;
    compare_positions();
    for (Vertex v : ours_.vertices()) {  // the next level starts from the same positions
      const glm::dvec3 p = v.position();
      om().set_point(OpenMesh::VertexHandle(om_of_[v.index()]), {p.x, p.y, p.z});
    }
    old_om_ = om_of_;
  }

  void subdivide_ours() {
    OpsOptions ops_options;
    ops_options.track = &reference_track();
    Ops ops(ours_, ops_options);
    if (options_.scheme == SubdivisionScheme::loop) {
      LoopOptions loop;
      loop.levels = 1;
      loop.weights = options_.loop_weights;
      loop.fixed_boundary = false;
      reference_track().loop_subdivide(ops, loop);
    } else {
      CatmullClarkOptions catmull_clark;
      catmull_clark.levels = 1;
      reference_track().catmull_clark_subdivide(ops, catmull_clark);
    }
  }

  void subdivide_openmesh() {
    if constexpr (std::is_same_v<OMesh, OmTriMesh>) {
      OpenMesh::Subdivider::Uniform::LoopT<OMesh, double> loop;
      loop.init_weights(static_cast<std::size_t>(max_valence(ours_)) + 1);
      loop(om(), 1);
    } else {
      OpenMesh::Subdivider::Uniform::CatmullClarkT<OMesh, double> catmull_clark;
      catmull_clark(om(), 1);
    }
  }

  bool same_counts() {  // nothing is deleted on either side, so OpenMesh's sizes are counts
    const std::size_t v = om().n_vertices(), e = om().n_edges(), f = om().n_faces();
    if (v == ours_.n_vertices() && e == ours_.n_edges() && f == ours_.n_faces()) return true;
    return fail("ours has " + std::to_string(ours_.n_vertices()) + " vertices, " +
                std::to_string(ours_.n_edges()) + " edges, " + std::to_string(ours_.n_faces()) +
                " faces; OpenMesh " + std::to_string(v) + ", " + std::to_string(e) + ", " +
                std::to_string(f));
  }

  // Old vertices keep their OpenMesh index (old_om_); a new vertex goes to the OpenMesh
  // vertex born from the same old edge or face.
  bool match() {
    const auto om_neighbours = [this](OpenMesh::VertexHandle v) { return om().vv_range(v); };
    const auto om_label = [this](OpenMesh::VertexHandle v) {
      return v.idx() < old_count_ ? v.idx() : kNew;
    };
    std::map<Origin, int> born_in_om;
    for (auto v : om().vertices()) {
      if (v.idx() < old_count_) continue;
      if (!born_in_om.emplace(origin_of(v, om_neighbours, om_label), v.idx()).second)
        throw InvalidInput("crosscheck_subdivision: level " + std::to_string(level_) + ": " +
                           describe(origin_of(v, om_neighbours, om_label)) +
                           " names two new vertices; two old faces have the same vertices, so "
                           "the new vertices cannot be matched");
    }
    const auto our_neighbours = [](Vertex v) { return v.neighbors(); };
    const auto our_label = [this](Vertex v) {
      return v.index() < old_om_.size() ? old_om_[v.index()] : kNew;
    };
    om_of_.assign(ours_.vertex_slots(), kNew);
    std::vector<bool> taken(om().n_vertices(), false);
    for (Vertex v : ours_.vertices()) {
      int m = our_label(v);
      if (m == kNew) {
        const Origin key = origin_of(v, our_neighbours, our_label);
        const auto found = born_in_om.find(key);
        if (found == born_in_om.end())
          return fail(to_string(v) + " (new, " + describe(key) +
                      ") has no OpenMesh vertex born from the same elements");
        m = found->second;
      }
      if (taken[m])
        return fail(to_string(v) + " matches OpenMesh vertex " + std::to_string(m) +
                    ", which another vertex matched already");
      taken[m] = true;
      om_of_[v.index()] = m;
    }
    return true;
  }

  bool same_faces() {
    std::vector<crosscheck::FaceKey> ours;
    for (Face f : ours_.faces()) {
      crosscheck::FaceKey key;
      for (Vertex v : f.vertices()) key.push_back(static_cast<Index>(om_of_[v.index()]));
      ours.push_back(crosscheck::normalised(std::move(key)));
    }
    std::sort(ours.begin(), ours.end());
    std::vector<Index> identity(om().n_vertices());
    for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<Index>(i);
    const std::string difference =
        crosscheck::face_set_difference(ours, crosscheck::face_set(om(), identity));
    if (difference.empty()) return true;
    return fail("faces (vertices named by OpenMesh index): " + difference);
  }

  // The rule that placed ours vertex v, for messages and for the exclusion.
  std::string rule_of(Vertex v) const {
    if (v.index() < old_om_.size() && old_om_[v.index()] != kNew)
      return was_boundary_[v.index()] ? "old boundary vertex" : "old interior vertex";
    for (Vertex n : v.neighbors())
      if (n.index() < old_om_.size() && old_om_[n.index()] != kNew) return "edge point";
    return "face point";
  }

  bool is_excluded(Vertex v) const {
    return options_.scheme == SubdivisionScheme::catmull_clark && options_.exclude_boundary_rule &&
           rule_of(v) == "old boundary vertex";
  }

  void compare_positions() {
    for (Vertex v : ours_.vertices()) {
      if (is_excluded(v)) {
        ++report_.excluded;
        continue;
      }
      const OpenMesh::Vec3d& q = om().point(OpenMesh::VertexHandle(om_of_[v.index()]));
      const glm::dvec3 theirs{q[0], q[1], q[2]};
      const double deviation = glm::length(v.position() - theirs) / diagonal_;
      ++report_.compared;
      report_.max_deviation = std::max(report_.max_deviation, deviation);
      if (!(deviation <= kTolerance)) {
        char relative[32];
        std::snprintf(relative, sizeof relative, "%.3g", deviation);
        fail(to_string(v) + " (" + rule_of(v) + ") is " + relative +
             " of the diagonal away from OpenMesh vertex " + std::to_string(om_of_[v.index()]) +
             ": ours " + format(v.position()) + ", OpenMesh " + format(theirs));
        return;
      }
    }
  }

  bool fail(const std::string& what) {
    report_.passed = false;
    if (report_.first_disagreement.empty())
      report_.first_disagreement = "level " + std::to_string(level_) + ": " + what;
    return false;
  }

  Mesh ours_;
  SubdivisionCheckOptions options_;
  OMesh om_;
  std::vector<int> old_om_;  // ours index -> OpenMesh index of the level's old vertices
  std::vector<int> om_of_;   // ours index -> OpenMesh index after the level
  std::vector<bool> was_boundary_;
  int old_count_ = 0;
  int level_ = 0;
  double diagonal_ = 1;
  SubdivisionCheckReport report_;
};

}  // namespace

SubdivisionCheckReport crosscheck_subdivision(const Mesh& mesh,
                                              const SubdivisionCheckOptions& options) {
  if (options.levels < 1)
    throw InvalidInput("crosscheck_subdivision: levels must be at least 1, not " +
                       std::to_string(options.levels));
  if (options.scheme == SubdivisionScheme::loop)  // the reference's own refusal, not the bridge's
    for (Face f : mesh.faces())
      if (!f.is_triangle())
        throw InvalidInput("crosscheck_subdivision: loop_subdivide takes triangle meshes only; " +
                           to_string(f) + " has degree " + std::to_string(f.degree()));
  const std::size_t before = query::self_intersections(mesh).size();
  SubdivisionCheckReport report = options.scheme == SubdivisionScheme::loop
                                      ? Session<OmTriMesh>(mesh, options).run()
                                      : Session<OmPolyMesh>(mesh, options).run();
  report.self_intersections_before = before;
  if (report.passed && before == 0 && report.self_intersections_after > 0) {
    report.passed = false;
    report.first_disagreement = "the input has no self-intersections, ours after level " +
                                std::to_string(options.levels) + " has " +
                                std::to_string(report.self_intersections_after) + " face pairs";
  }
  return report;
}

}  // namespace dgp
