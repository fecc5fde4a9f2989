// Mesh::garbage_collection: compacts every array and attribute, keeping relative order.
#include "mesh/mesh.h"

namespace dgp {
namespace {

// Old -> new index for a kind whose erased slots are marked by is_erased(i).
template <class IsErased>
std::vector<Index> compaction(std::size_t n, IsErased is_erased, std::size_t& kept) {
  std::vector<Index> remap(n, kNoIndex);
  kept = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!is_erased(Index(i))) remap[i] = Index(kept++);
  return remap;
}

Index through(const std::vector<Index>& remap, Index i) {
  return i < remap.size() ? remap[i] : kNoIndex;  // kNoIndex stays kNoIndex
}

}  // namespace

Remap Mesh::garbage_collection() {
#ifdef DGP_CHECKED
  check_writable("Mesh::garbage_collection");
#endif
  Remap remap;
  std::size_t nv = 0, ne = 0, nf = 0;
  remap.vertex = compaction(
      vertex_slots(), [&](Index i) { return is_erased(ElementKind::Vertex, i); }, nv);
  remap.edge = compaction(
      edge_slots(), [&](Index i) { return is_erased(ElementKind::Edge, i); }, ne);
  remap.face = compaction(
      face_slots(), [&](Index i) { return is_erased(ElementKind::Face, i); }, nf);
  std::vector<Index> halfedge_remap(halfedges_.size());
  for (Index h = 0; h < halfedges_.size(); ++h) halfedge_remap[h] = remap.halfedge(h);

  if (observer_) observer_->before_whole_mesh_write(WholeMeshWrite::GarbageCollection);
  for (Index h = 0; h < halfedges_.size(); ++h) {
    const Index to = halfedge_remap[h];
    if (to == kNoIndex) continue;
    const HalfedgeRecord r = halfedges_[h];
    halfedges_[to] = {through(halfedge_remap, r.next), through(halfedge_remap, r.prev),
                      through(remap.vertex, r.vertex), through(remap.face, r.face)};
  }
  for (Index v = 0; v < vertex_halfedge_.size(); ++v) {
    const Index to = remap.vertex[v];
    if (to == kNoIndex) continue;
    vertex_halfedge_[to] = through(halfedge_remap, vertex_halfedge_[v]);
    positions_[to] = positions_[v];
  }
  for (Index f = 0; f < face_halfedge_.size(); ++f)
    if (remap.face[f] != kNoIndex)
      face_halfedge_[remap.face[f]] = through(halfedge_remap, face_halfedge_[f]);

  halfedges_.resize(2 * ne);
  vertex_halfedge_.resize(nv);
  positions_.resize(nv);
  face_halfedge_.resize(nf);
  std::fill(std::begin(erased_), std::end(erased_), 0);
  registries_[int(ElementKind::Vertex)].compact_all(remap.vertex, nv);
  registries_[int(ElementKind::Halfedge)].compact_all(halfedge_remap, 2 * ne);
  registries_[int(ElementKind::Edge)].compact_all(remap.edge, ne);
  registries_[int(ElementKind::Face)].compact_all(remap.face, nf);
  if (observer_) observer_->after_whole_mesh_write(WholeMeshWrite::GarbageCollection);
  return remap;
}

}  // namespace dgp
