#pragma once
// The halfedge mesh: index storage, halfedges allocated in twin pairs (twin(h) = h ^ 1,
// edge(h) = h / 2). Boundary halfedges have no face and are linked by next into loops; a
// boundary vertex stores its outgoing boundary halfedge, so is_boundary(v) is O(1).
//
// Connectivity and positions change only through the handle setters, allocation
// (new_vertex, new_edge, new_face) and erase. Erasure is deferred: erased elements keep
// their slot until garbage_collection(), which compacts and returns the index remap.
//
// Example:
//   for (Vertex v : mesh.vertices())
//     for (Vertex w : v.neighbors()) { ... }

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/attributes.h"
#include "mesh/handles.h"

namespace dgp {

// The storage of one halfedge: what the journal records and the validator walks.
struct HalfedgeRecord {
  Index next = kNoIndex;
  Index prev = kNoIndex;
  Index vertex = kNoIndex;  // origin; kErased when the edge is erased
  Index face = kNoIndex;    // kNoIndex on the boundary
  bool operator==(const HalfedgeRecord&) const = default;
};

// What rewrites every record at once: garbage_collection(), or the mesh replaced by an
// assignment (copy or move) or adopt_storage().
enum class WholeMeshWrite { GarbageCollection, Replacement };

// Told before any record changes, so a journal can save its before-image. It belongs to
// the Mesh object, not to its value: assignment keeps the target's observer (and tells it
// the whole mesh is replaced); a copy or a move starts without one.
class MeshObserver {
 public:
  virtual ~MeshObserver() = default;
  virtual void before_write(ElementKind kind, Index index) = 0;
  // Vertex::set_position: a vertex record written, its connectivity unchanged.
  virtual void before_position_write(Index vertex) { before_write(ElementKind::Vertex, vertex); }
  virtual void after_allocate(ElementKind kind, Index index) = 0;
  virtual void before_whole_mesh_write(WholeMeshWrite) {}  // a journal saves the whole image
  virtual void after_whole_mesh_write(WholeMeshWrite) {}
};

// Index remap returned by garbage_collection(): old index -> new index, kNoIndex if erased.
struct Remap {
  std::vector<Index> vertex;
  std::vector<Index> edge;
  std::vector<Index> face;
  Index halfedge(Index old) const {
    const Index e = edge[old / 2];
    return e == kNoIndex ? kNoIndex : 2 * e + (old & 1);
  }
};

namespace detail {
template <class H>
class ElementRange;

// How many FreezeGuards hold a mesh. It belongs to the object, not to its value: a copy or
// a move starts unfrozen, and assignment keeps the target's count.
class FreezeCount {
 public:
  FreezeCount() = default;
  FreezeCount(const FreezeCount&) noexcept {}
  FreezeCount& operator=(const FreezeCount&) noexcept { return *this; }
  bool any() const { return count_.load(std::memory_order_relaxed) != 0; }
  void add() const { count_.fetch_add(1, std::memory_order_relaxed); }
  void remove() const { count_.fetch_sub(1, std::memory_order_relaxed); }

 private:
  mutable std::atomic<std::uint32_t> count_{0};
};
}  // namespace detail
using VertexRange = detail::ElementRange<Vertex>;
using HalfedgeRange = detail::ElementRange<Halfedge>;
using EdgeRange = detail::ElementRange<Edge>;
using FaceRange = detail::ElementRange<Face>;

class Mesh {
 public:
  Mesh() = default;
  // Copies and moves take connectivity and positions, never the observer or the freeze
  // state (see MeshObserver, FreezeGuard). Assignment is a write of the whole mesh: the
  // target's observer is told (before_whole_mesh_write), and in checked builds a frozen
  // target throws. A move from an observed or frozen mesh copies it, so that mesh and its
  // observer keep their value.
  Mesh(const Mesh& other);  // deep copy of connectivity and positions (not attributes)
  Mesh& operator=(const Mesh& other);
  Mesh(Mesh&& other) noexcept;    // copies an observed or frozen `other` (see above)
  Mesh& operator=(Mesh&& other);  // may throw: FrozenMesh, and whatever the observer throws
  ~Mesh() = default;

  // Live element counts (erased ones excluded) [O(1)].
  std::size_t n_vertices() const { return vertex_halfedge_.size() - erased_[0]; }
  std::size_t n_halfedges() const { return 2 * n_edges(); }
  std::size_t n_edges() const { return halfedges_.size() / 2 - erased_[2]; }
  std::size_t n_faces() const { return face_halfedge_.size() - erased_[3]; }
  // Slot counts, erased ones included: the range of valid indices.
  std::size_t vertex_slots() const { return vertex_halfedge_.size(); }
  std::size_t halfedge_slots() const { return halfedges_.size(); }
  std::size_t edge_slots() const { return halfedges_.size() / 2; }
  std::size_t face_slots() const { return face_halfedge_.size(); }
  std::size_t slots(ElementKind kind) const;
  bool has_garbage() const;

  // Example: for (Face f : mesh.faces()) { ... }  (skips erased elements)
  VertexRange vertices();
  HalfedgeRange halfedges();
  EdgeRange edges();
  FaceRange faces();

  Vertex vertex(Index i) { return {this, i}; }
  Halfedge halfedge(Index i) { return {this, i}; }
  Edge edge(Index i) { return {this, i}; }
  Face face(Index i) { return {this, i}; }

  // Read-only navigation of a const mesh. Handles carry a non-const pointer, so code that
  // holds a const Mesh& promises not to call setters on them.
  VertexRange vertices() const;
  HalfedgeRange halfedges() const;
  EdgeRange edges() const;
  FaceRange faces() const;
  Vertex vertex(Index i) const { return {const_cast<Mesh*>(this), i}; }
  Halfedge halfedge(Index i) const { return {const_cast<Mesh*>(this), i}; }
  Edge edge(Index i) const { return {const_cast<Mesh*>(this), i}; }
  Face face(Index i) const { return {const_cast<Mesh*>(this), i}; }

  // One boundary halfedge per boundary loop, in index order [O(H)].
  std::vector<Halfedge> boundary_loops() const;

  // Allocation. New records are unset (kNoIndex) until the caller links them.
  Vertex new_vertex(const glm::dvec3& position);
  Halfedge new_edge(Vertex from, Vertex to);  // returns from->to; its twin is to->from
  Face new_face();
  void reserve(std::size_t vertices, std::size_t edges, std::size_t faces);
  // For the builder: takes over arrays it filled at their final size, replacing the whole
  // storage (an observer is told, as for an assignment). The caller guarantees a valid
  // mesh (the builder checked the soup) [O(1)].
  void adopt_storage(std::vector<HalfedgeRecord> halfedges, std::vector<Index> vertex_halfedge,
                     std::vector<glm::dvec3> positions, std::vector<Index> face_halfedge);

  // Deferred erasure: marks the element; its slot stays until garbage_collection().
  void erase(Vertex v);
  void erase(Edge e);  // erases both halfedges
  void erase(Face f);

  // Compacts all arrays (and attributes) and returns old -> new indices [O(V + E + F)].
  Remap garbage_collection();

  // Unchecked raw storage, for the validator, describe() and the journal. These read the
  // arrays as they are, so they work on a broken mesh where handle navigation would not.
  const HalfedgeRecord& halfedge_record(Index h) const { return halfedges_[h]; }
  Index vertex_halfedge(Index v) const { return vertex_halfedge_[v]; }
  const glm::dvec3& vertex_position(Index v) const { return positions_[v]; }
  Index face_halfedge(Index f) const { return face_halfedge_[f]; }
  bool is_erased(ElementKind kind, Index i) const;
  const std::vector<glm::dvec3>& positions() const { return positions_; }

  // Raw writes restoring a saved image: for the journal only.
  void restore_halfedge(Index h, const HalfedgeRecord& record);
  void restore_vertex(Index v, Index halfedge, const glm::dvec3& position);
  void restore_face(Index f, Index halfedge);
  void restore_sizes(std::size_t vertices, std::size_t edges, std::size_t faces);

  void set_observer(MeshObserver* observer) { observer_ = observer; }
  MeshObserver* observer() const { return observer_; }
  detail::AttributeRegistry& attributes(ElementKind kind) { return registries_[int(kind)]; }

  // Throws InvalidHandle naming `call` unless h is a live element of this mesh. Runs only
  // in checked builds (DGP_CHECKED), where every handle use calls it.
  void check(const detail::Handle& h, ElementKind kind, const char* call) const;

  // True while a FreezeGuard holds this mesh. In checked builds every write (the handle
  // setters, allocation, erase, garbage_collection, reserve, the raw restores, copy and move
  // assignment) then throws FrozenMesh naming the call; unchecked builds do not look.
  bool is_frozen() const { return frozen_.any(); }
  // Throws FrozenMesh "`call` on a frozen mesh" when frozen. \throw FrozenMesh [O(1)]
  void check_writable(const char* call) const;

 private:
  friend class Vertex;
  friend class Halfedge;
  friend class Edge;
  friend class Face;
  friend class FreezeGuard;

  void notify_write(ElementKind kind, Index i) {
    if (observer_) observer_->before_write(kind, i);
  }
  void notify_position_write(Index v) {
    if (observer_) observer_->before_position_write(v);
  }
  // Replaces the whole storage by `replace()`, telling the observer around it.
  template <class Replace>
  void replace_storage(Replace replace);
  void copy_storage(const Mesh& other);  // connectivity and positions; attributes dropped
  void take_storage(Mesh& other);        // leaves `other` empty

  std::vector<HalfedgeRecord> halfedges_;
  std::vector<Index> vertex_halfedge_;
  std::vector<glm::dvec3> positions_;
  std::vector<Index> face_halfedge_;
  std::size_t erased_[4] = {0, 0, 0, 0};  // per ElementKind (halfedge entry unused)
  detail::AttributeRegistry registries_[4];
  MeshObserver* observer_ = nullptr;
  detail::FreezeCount frozen_;
};

// Makes `mesh` read-only while it lives (see Mesh::is_frozen): held by whoever gives a mesh
// to code that must only read it, e.g. the grader around the student's const queries and
// the judge around the meshes it compares. Handles carry a non-const Mesh*, so a const
// Mesh& alone does not stop `mesh.vertex(0).set_position(p)`; in checked builds this does.
// Guards nest, and several threads may hold the same mesh.
//   { FreezeGuard frozen(mesh); answer = track.closest_point_on_mesh(mesh, p); }
class FreezeGuard {
 public:
  explicit FreezeGuard(const Mesh& mesh) : mesh_(mesh) { mesh_.frozen_.add(); }
  ~FreezeGuard() { mesh_.frozen_.remove(); }
  FreezeGuard(const FreezeGuard&) = delete;
  FreezeGuard& operator=(const FreezeGuard&) = delete;

 private:
  const Mesh& mesh_;
};

}  // namespace dgp

#include "mesh/mesh_inline.h"
