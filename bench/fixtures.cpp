#include "fixtures.h"

#include <exception>
#include <malloc.h>
#include <map>
#include <sstream>

#include "mesh/builder.h"
#include "mesh/validate.h"
#include "ours_side.h"

namespace dgp::bench {
namespace {

constexpr double kDeletedFaceFraction = 0.10;
constexpr std::uint64_t kDeletionSeed = 7;

std::string count_mismatch(const char* what, const Mesh& ours, const OmMesh& om) {
  if (ours.n_vertices() == om.n_vertices() && ours.n_edges() == om.n_edges() &&
      ours.n_faces() == om.n_faces())
    return {};
  std::ostringstream out;
  out << what << ": counts differ: ours V" << ours.n_vertices() << " E" << ours.n_edges() << " F"
      << ours.n_faces() << ", OpenMesh V" << om.n_vertices() << " E" << om.n_edges() << " F"
      << om.n_faces();
  return out.str();
}

std::string first_violation(const char* what, const Mesh& mesh) {
  const ValidationReport report = validate(mesh);
  if (report.ok()) return {};
  return std::string(what) + ": validate: " + std::to_string(report.errors()) + " errors, first " +
         (report.violations.empty() ? "?" : report.violations.front().to_string());
}

std::string build_and_check(Fixture& f) {
  f.ours = mesh_from_soup(f.data->soup);
  const std::size_t refused = build_openmesh(f.data->soup, 0, f.openmesh);
  if (refused > 0) return "OpenMesh refused " + std::to_string(refused) + " faces";
  if (auto e = count_mismatch("build", f.ours, f.openmesh); !e.empty()) return e;
  if (traverse(f.ours) != traverse(f.openmesh)) return "traversal sums differ";
  return first_violation("build", f.ours);
}

std::string delete_and_check(Fixture& f) {
  const auto picked = pick_deletions(f.ours, kDeletedFaceFraction, kDeletionSeed);
  f.ours_deleted = f.ours;
  delete_vertices(f.ours_deleted, picked);
  f.openmesh_deleted = f.openmesh;
  request_status(f.openmesh_deleted);
  delete_vertices(f.openmesh_deleted, picked);
  f.deleted_faces = f.ours.n_faces() - f.ours_deleted.n_faces();
  // Collect copies once to check both sides end up with the same mesh.
  Mesh ours = f.ours_deleted;
  OmMesh om = f.openmesh_deleted;
  ours.garbage_collection();
  om.garbage_collection();
  // Counts only: OpenMesh fills holes from the back, so its indices are permuted.
  if (auto e = count_mismatch("after garbage collection", ours, om); !e.empty()) return e;
  return first_violation("after garbage collection", ours);
}

std::map<const Dataset*, std::unique_ptr<Fixture>>& cache() {
  static std::map<const Dataset*, std::unique_ptr<Fixture>> fixtures;
  return fixtures;
}

template <class Step>
void guarded(Fixture& f, Step step) {
  if (!f.error.empty()) return;
  try {
    f.error = step(f);
  } catch (const std::exception& e) {
    f.error = e.what();
  }
}

}  // namespace

Fixture& fixture(const Dataset& data) {
  auto& slot = cache()[&data];
  if (!slot) {
    slot = std::make_unique<Fixture>();
    slot->data = &data;
    guarded(*slot, build_and_check);
  }
  return *slot;
}

Fixture& fixture_with_deletions(const Dataset& data) {
  Fixture& f = fixture(data);
  if (!f.has_deleted) {
    f.has_deleted = true;
    guarded(f, delete_and_check);
  }
  return f;
}

std::size_t heap_in_use() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

}  // namespace dgp::bench
