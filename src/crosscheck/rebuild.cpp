// Check 1: a mesh rebuilds in OpenMesh, and back, with the same counts, Euler
// characteristic, boundary loops and faces.
#include <string>

#include "assignment/track.h"
#include "crosscheck/bridge.h"
#include "crosscheck/crosscheck.h"
#include "crosscheck/face_sets.h"
#include "mesh/builder.h"

namespace dgp {
namespace {

using crosscheck::OpenMeshCounts;

OpenMeshCounts our_counts(const Mesh& mesh) {
  return {mesh.n_vertices(), mesh.n_edges(), mesh.n_faces(), mesh.boundary_loops().size()};
}

long euler(const OpenMeshCounts& c) { return long(c.vertices) - long(c.edges) + long(c.faces); }

std::string describe(const OpenMeshCounts& c) {
  // Appended piecewise: GCC 12 -O3 gives a false -Wrestrict on "literal" + std::string.
  std::string text = "V";
  text += std::to_string(c.vertices);
  text += " E";
  text += std::to_string(c.edges);
  text += " F";
  text += std::to_string(c.faces);
  text += " chi ";
  text += std::to_string(euler(c));
  text += ", ";
  text += std::to_string(c.boundary_loops);
  return text + " boundary loops";
}

// "" when the counts agree, else what differs.
std::string compare_counts(const OpenMeshCounts& ours, const OpenMeshCounts& theirs,
                           const std::string& side) {
  if (ours.vertices == theirs.vertices && ours.edges == theirs.edges &&
      ours.faces == theirs.faces && ours.boundary_loops == theirs.boundary_loops)
    return "";
  return side + " has " + describe(theirs) + ", ours " + describe(ours);
}

void fail(CrosscheckReport& report, const std::string& what) {
  report.passed = false;
  if (report.first_disagreement.empty()) report.first_disagreement = what;
}

}  // namespace

CrosscheckReport crosscheck_rebuild(const Mesh& mesh) {
  CrosscheckReport report;
  const OpenMeshCounts ours = our_counts(mesh);
  const auto copy = crosscheck::to_openmesh<crosscheck::OmPolyMesh>(mesh);
  if (std::string d = compare_counts(ours, crosscheck::openmesh_counts(copy.mesh), "OpenMesh");
      !d.empty())
    return fail(report, d), report;
  std::vector<Index> identity(copy.mesh.n_vertices());
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<Index>(i);
  const auto our_faces = crosscheck::face_set(mesh, true);
  if (std::string d =
          crosscheck::face_set_difference(our_faces, crosscheck::face_set(copy.mesh, identity));
      !d.empty())
    return fail(report, "OpenMesh copy: " + d), report;
  const Mesh back = mesh_from_soup(crosscheck::soup_from_openmesh(copy.mesh));
  if (std::string d = compare_counts(ours, our_counts(back), "the mesh rebuilt from OpenMesh");
      !d.empty())
    return fail(report, d), report;
  if (std::string d = crosscheck::face_set_difference(our_faces, crosscheck::face_set(back, true));
      !d.empty())
    fail(report, "mesh rebuilt from OpenMesh: " + d);
  return report;
}

std::optional<Mesh> triangulated_copy(const Mesh& mesh) {
  Mesh copy = mesh;
  const Track& reference = reference_track();
  const std::size_t slots = copy.face_slots();  // new triangles need no triangulation
  for (Index f = 0; f < slots; ++f) {
    if (copy.is_erased(ElementKind::Face, f) || copy.face(f).is_triangle()) continue;
    if (!reference.triangulate_face(copy, copy.face(f))) return std::nullopt;
  }
  return copy;
}

}  // namespace dgp
