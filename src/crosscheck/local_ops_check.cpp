// Check 2: random flip/split/collapse sequences in the reference and in OpenMesh's TriMesh.
// Edges are named by their vertex pair; a correspondence map (ours index <-> OpenMesh
// handle) follows the vertices that split creates and collapse removes. OpenMesh is never
// garbage-collected during a sequence, so its handles stay put.
#include <algorithm>
#include <random>
#include <string>

#include <glm/geometric.hpp>

#include "assignment/track.h"
#include "crosscheck/bridge.h"
#include "crosscheck/crosscheck.h"
#include "crosscheck/face_sets.h"
#include "mesh/geometry.h"
#include "mesh/validate.h"
#include "query/self_intersection.h"

namespace dgp {
namespace {

using crosscheck::OmTriMesh;
using OmVertex = OpenMesh::VertexHandle;

// Collapse rule 5 [ours] (local_ops.h): an edge of a tetrahedron, i.e. both ends interior
// of degree 3 and all four faces around them triangles. OpenMesh's is_collapse_ok allows
// it and leaves a pillow; the reference refuses. Mirrors the reference's leaves_pillow().
bool is_tetrahedron_edge(Edge e) {
  const Halfedge h = e.halfedge(), t = h.twin();
  const Vertex a = h.vertex(), b = h.tip();
  const auto is_triangle = [](Halfedge s) { return !s.is_boundary() && s.face().is_triangle(); };
  if (!is_triangle(h) || !is_triangle(t) || a.is_boundary() || b.is_boundary()) return false;
  if (a.degree() != 3 || b.degree() != 3) return false;
  return is_triangle(h.prev().twin()) && is_triangle(h.next().twin());
}

glm::dvec3 to_glm(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

class Session {
 public:
  Session(const Mesh& mesh, const LocalOpsOptions& options)
      : ours_(mesh),
        om_(crosscheck::to_openmesh<OmTriMesh>(mesh)),
        options_(options),
        rng_(options.seed),
        reference_(reference_track()),
        tolerance_(1e-12 * std::max(bounding_box(mesh).diagonal(), 1e-300)) {}

  CrosscheckReport run() {
    for (op_ = 0; op_ < options_.operations && report_.passed && ours_.n_edges() > 0; ++op_) {
      step();
      if (report_.passed && (op_ + 1) % options_.compare_every == 0) compare();
    }
    if (report_.passed) compare();
    if (report_.passed) finish();
    if (report_.passed) report_.self_intersections_after = query::self_intersections(ours_).size();
    return report_;
  }

 private:
  void step() {
    const Edge e = random_edge();
    const int kind = std::uniform_int_distribution<int>(0, 2)(rng_);
    const Vertex a = e.v0(), b = e.v1();
    const OmVertex ha = handle(a), hb = handle(b);
    if (!ha.is_valid() || !hb.is_valid())
      return fail("op #" + std::to_string(op_) + ": " + pair(a, b) +
                  " has no OpenMesh counterpart");
    const auto heh = om_.mesh.find_halfedge(ha, hb);
    if (!heh.is_valid())
      return fail("op #" + std::to_string(op_) + ": OpenMesh has no " + pair(a, b));
    ++report_.operations;
    if (kind == 0) flip(e, om_.mesh.edge_handle(heh));
    if (kind == 1) split(e, om_.mesh.edge_handle(heh));
    if (kind == 2) collapse(e, heh);
  }

  OmVertex handle(Vertex v) const {
    return v.index() < om_.handle_of.size() ? om_.handle_of[v.index()] : OmVertex();
  }

  Edge random_edge() {
    std::uniform_int_distribution<Index> pick(0, static_cast<Index>(ours_.edge_slots() - 1));
    for (;;)
      if (const Index e = pick(rng_); !ours_.is_erased(ElementKind::Edge, e)) return ours_.edge(e);
  }

  // The first applied operation at or after options_.skip_on_openmesh (tests only).
  bool skipped() {
    if (is_skip_done_ || op_ < options_.skip_on_openmesh) return false;
    return is_skip_done_ = true;
  }

  void flip(Edge e, OpenMesh::EdgeHandle eh) {
    const std::string what = "flip of " + pair(e.v0(), e.v1());
    const bool is_ok = om_.mesh.is_flip_ok(eh);
    const bool applied = reference_.flip_edge(ours_, e).has_value();
    if (applied != is_ok) return refusal_mismatch(what, applied, "is_flip_ok");
    if (!applied) return void(++report_.refusals_agreed);
    if (!skipped()) om_.mesh.flip(eh);
    ++report_.flips;
  }

  void split(Edge e, OpenMesh::EdgeHandle eh) {
    const OmVertex a = handle(e.v0()), b = handle(e.v1());
    const std::optional<Vertex> m = reference_.split_edge(ours_, e);
    if (!m)
      return fail("op #" + std::to_string(op_) + " split of " + pair(e.v0(), e.v1()) +
                  ": the reference refused a split");
    ++report_.splits;
    if (skipped()) return;
    const OmVertex vh = om_.mesh.split(eh, 0.5 * (om_.mesh.point(a) + om_.mesh.point(b)));
    link(m->index(), vh);
  }

  void collapse(Edge e, OpenMesh::HalfedgeHandle heh) {
    const Vertex a = e.v0(), b = e.v1();  // the reference keeps b, OpenMesh heh's to-vertex
    const std::string what = "collapse of " + pair(a, b);
    const Index removed = a.index();
    const bool is_ok = om_.mesh.is_collapse_ok(heh), is_ours_rule = is_tetrahedron_edge(e);
    const bool applied = reference_.collapse_edge(ours_, e).has_value();
    if (!applied && is_ok && is_ours_rule) return void(++report_.excluded);
    if (applied != is_ok) return refusal_mismatch(what, applied, "is_collapse_ok");
    if (!applied) return void(++report_.refusals_agreed);
    ++report_.collapses;
    if (skipped()) return;
    const OmVertex from = om_.mesh.from_vertex_handle(heh), to = om_.mesh.to_vertex_handle(heh);
    const OpenMesh::Vec3d mid = 0.5 * (om_.mesh.point(from) + om_.mesh.point(to));
    om_.mesh.collapse(heh);
    om_.mesh.set_point(to, mid);
    om_.index_of[from.idx()] = kNoIndex;
    om_.handle_of[removed] = OmVertex();
  }

  void link(Index ours, OmVertex vh) {
    if (ours >= om_.handle_of.size()) om_.handle_of.resize(ours + 1);
    if (static_cast<std::size_t>(vh.idx()) >= om_.index_of.size())
      om_.index_of.resize(vh.idx() + 1, kNoIndex);
    om_.handle_of[ours] = vh;
    om_.index_of[vh.idx()] = ours;
  }

  void compare();

  // The final mesh is valid and passes the rebuild check (every mesh the reference
  // produces rebuilds in OpenMesh).
  void finish() {
    const std::string when = "after op #" + std::to_string(op_) + ": ";
    if (const ValidationReport valid = validate(ours_); !valid.ok())
      return fail(when + "our mesh is invalid: " + valid.summary());
    if (const CrosscheckReport rebuilt = crosscheck_rebuild(ours_); !rebuilt.passed)
      fail(when + "rebuild: " + rebuilt.first_disagreement);
  }

  void refusal_mismatch(const std::string& what, bool applied, const char* predicate) {
    fail("op #" + std::to_string(op_) + " " + what + ": the reference " +
         (applied ? "applied it but OpenMesh's " : "refused it but OpenMesh's ") + predicate +
         (applied ? " refuses it" : " allows it"));
  }

  void fail(const std::string& what) {
    report_.passed = false;
    if (report_.first_disagreement.empty()) report_.first_disagreement = what;
  }

  static std::string pair(Vertex a, Vertex b) {
    return "edge v" + std::to_string(a.index()) + "-v" + std::to_string(b.index());
  }

  Mesh ours_;
  crosscheck::OpenMeshCopy<OmTriMesh> om_;
  LocalOpsOptions options_;
  std::mt19937_64 rng_;
  const Track& reference_;
  double tolerance_;
  std::size_t op_ = 0;
  bool is_skip_done_ = false;
  CrosscheckReport report_;
};

// Vertex count, faces as cyclic sequences of our vertex ids, then positions.
void Session::compare() {
  const std::string when = "after op #" + std::to_string(op_) + ": ";
  std::size_t om_vertices = 0;
  for ([[maybe_unused]] auto v : om_.mesh.vertices()) ++om_vertices;
  if (om_vertices != ours_.n_vertices())
    return fail(when + "OpenMesh has " + std::to_string(om_vertices) + " vertices, ours " +
                std::to_string(ours_.n_vertices()));
  const std::string faces = crosscheck::face_set_difference(
      crosscheck::face_set(ours_, false), crosscheck::face_set(om_.mesh, om_.index_of));
  if (!faces.empty()) return fail(when + faces);
  for (Vertex v : ours_.vertices()) {
    const OmVertex vh = handle(v);
    if (!vh.is_valid())
      return fail(when + "v" + std::to_string(v.index()) + " has no OpenMesh counterpart");
    const double d = glm::length(v.position() - to_glm(om_.mesh.point(vh)));
    if (!(d <= tolerance_))
      return fail(when + "v" + std::to_string(v.index()) + " is " + std::to_string(d) +
                  " away from its OpenMesh vertex (tolerance " + std::to_string(tolerance_) + ")");
  }
}

}  // namespace

CrosscheckReport crosscheck_local_ops(const Mesh& mesh, const LocalOpsOptions& options) {
  if (options.compare_every == 0) throw InvalidInput("crosscheck_local_ops: compare_every is 0");
  for (Face f : mesh.faces())
    if (!f.is_triangle())
      throw InvalidInput("crosscheck_local_ops: " + to_string(f) + " is not a triangle");
  const std::size_t before = query::self_intersections(mesh).size();
  CrosscheckReport report = Session(mesh, options).run();
  report.self_intersections_before = before;
  return report;
}

CrosscheckReport crosscheck_local_ops(const Mesh& mesh, std::size_t operations,
                                      std::uint64_t seed) {
  LocalOpsOptions options;
  options.operations = operations;
  options.seed = seed;
  return crosscheck_local_ops(mesh, options);
}

}  // namespace dgp
