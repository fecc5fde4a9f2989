#pragma once
// One-line bodies of the handle methods, and the circulator and element ranges.
// Included by mesh.h only.

#include <iterator>

#include "mesh/errors.h"

namespace dgp {
namespace detail {

[[noreturn]] void throw_orbit_not_closed(Halfedge start, const char* what);
[[noreturn]] void throw_frozen(const char* call);

#ifdef DGP_CHECKED
void check_handle(const Handle& h, ElementKind kind, const char* call);
void check_argument(const Mesh* mesh, const Handle& arg, ElementKind kind, const char* call,
                    bool null_allowed);
#define DGP_CHECK(kind, call) ::dgp::detail::check_handle(*this, kind, call)
#define DGP_CHECK_ARG(arg, kind, call, null_ok) \
  ::dgp::detail::check_argument(mesh_, arg, kind, call, null_ok)
#define DGP_CHECK_WRITABLE(call) mesh_->check_writable(call)
#else
#define DGP_CHECK(kind, call) ((void)0)
#define DGP_CHECK_ARG(arg, kind, call, null_ok) ((void)0)
#define DGP_CHECK_WRITABLE(call) ((void)0)
#endif

// Walks halfedges from `start` by Step until it returns to `start`, yielding Map(h) for
// each halfedge Map accepts. A walk that does not close within the mesh's halfedge count
// throws TopologyError instead of looping forever on a broken mesh.
template <class Step, class Map>
class Orbit {
 public:
  explicit Orbit(Halfedge start) : start_(start) {}

  class iterator {
   public:
    using value_type = decltype(Map::apply(Halfedge{}));
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(Halfedge start) : start_(start), current_(start), done_(start.is_null()) {
      if (!done_) limit_ = start.mesh()->halfedge_slots();
      skip_rejected();
    }
    value_type operator*() const { return Map::apply(current_); }
    iterator& operator++() {
      advance();
      skip_rejected();
      return *this;
    }
    void operator++(int) { ++*this; }
    bool operator==(std::default_sentinel_t) const { return done_; }

   private:
    void advance() {
      current_ = Step::apply(current_);
      if (current_ == start_) done_ = true;
      if (++steps_ > limit_) throw_orbit_not_closed(start_, Step::name);
    }
    void skip_rejected() {
      while (!done_ && !Map::accept(current_)) advance();
    }
    Halfedge start_;
    Halfedge current_;
    bool done_ = true;
    std::size_t steps_ = 0;
    std::size_t limit_ = 0;
  };

  iterator begin() const { return iterator(start_); }
  std::default_sentinel_t end() const { return {}; }

 private:
  Halfedge start_;
};

struct NextStep {
  static constexpr const char* name = "next-cycle";
  static Halfedge apply(Halfedge h) { return h.next(); }
};
struct RotateStep {
  static constexpr const char* name = "vertex fan";
  static Halfedge apply(Halfedge h) { return h.twin().next(); }
};
struct AcceptAll {
  static bool accept(Halfedge) { return true; }
};
struct ToSelf : AcceptAll {
  static Halfedge apply(Halfedge h) { return h; }
};
struct ToTwin : AcceptAll {
  static Halfedge apply(Halfedge h) { return h.twin(); }
};
struct ToTip : AcceptAll {
  static Vertex apply(Halfedge h) { return h.tip(); }
};
struct ToVertex : AcceptAll {
  static Vertex apply(Halfedge h) { return h.vertex(); }
};
struct ToEdge : AcceptAll {
  static Edge apply(Halfedge h) { return h.edge(); }
};
struct ToFace {
  static bool accept(Halfedge h) { return !h.is_boundary(); }
  static Face apply(Halfedge h) { return h.face(); }
};
struct ToTwinFace {
  static bool accept(Halfedge h) { return !h.twin().is_boundary(); }
  static Face apply(Halfedge h) { return h.twin().face(); }
};

// All live elements of one kind, in index order.
template <class H>
class ElementRange {
 public:
  explicit ElementRange(Mesh* mesh) : mesh_(mesh) {}
  class iterator {
   public:
    using value_type = H;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    iterator(Mesh* mesh, Index i) : mesh_(mesh), i_(i), n_(Index(mesh->slots(H::kind))) {
      skip_erased();
    }
    H operator*() const { return H(mesh_, i_); }
    iterator& operator++() {
      ++i_;
      skip_erased();
      return *this;
    }
    void operator++(int) { ++*this; }
    bool operator==(std::default_sentinel_t) const { return i_ >= n_; }

   private:
    void skip_erased() {
      while (i_ < n_ && mesh_->is_erased(H::kind, i_)) ++i_;
    }
    Mesh* mesh_ = nullptr;
    Index i_ = 0;
    Index n_ = 0;
  };
  iterator begin() const { return iterator(mesh_, 0); }
  std::default_sentinel_t end() const { return {}; }

 private:
  Mesh* mesh_;
};

}  // namespace detail

// --- Halfedge ---
inline Halfedge Halfedge::twin() const {
  DGP_CHECK(kind, "Halfedge::twin");
  return {mesh_, index_ ^ 1u};
}
inline Halfedge Halfedge::next() const {
  DGP_CHECK(kind, "Halfedge::next");
  return {mesh_, mesh_->halfedges_[index_].next};
}
inline Halfedge Halfedge::prev() const {
  DGP_CHECK(kind, "Halfedge::prev");
  return {mesh_, mesh_->halfedges_[index_].prev};
}
inline Vertex Halfedge::vertex() const {
  DGP_CHECK(kind, "Halfedge::vertex");
  return {mesh_, mesh_->halfedges_[index_].vertex};
}
inline Vertex Halfedge::tip() const {
  DGP_CHECK(kind, "Halfedge::tip");
  return {mesh_, mesh_->halfedges_[index_ ^ 1u].vertex};
}
inline Edge Halfedge::edge() const {
  DGP_CHECK(kind, "Halfedge::edge");
  return {mesh_, index_ / 2};
}
inline Face Halfedge::face() const {
  DGP_CHECK(kind, "Halfedge::face");
  return {mesh_, mesh_->halfedges_[index_].face};
}
inline bool Halfedge::is_boundary() const {
  DGP_CHECK(kind, "Halfedge::is_boundary");
  return mesh_->halfedges_[index_].face == kNoIndex;
}
inline bool Halfedge::is_erased() const { return mesh_->is_erased(ElementKind::Halfedge, index_); }
inline void Halfedge::set_next(Halfedge next) const {
  DGP_CHECK(kind, "Halfedge::set_next");
  DGP_CHECK_WRITABLE("Halfedge::set_next");
  DGP_CHECK_ARG(next, kind, "Halfedge::set_next", false);
  mesh_->notify_write(kind, index_);
  mesh_->notify_write(kind, next.index_);
  mesh_->halfedges_[index_].next = next.index_;
  mesh_->halfedges_[next.index_].prev = index_;
}
inline void Halfedge::set_vertex(Vertex origin) const {
  DGP_CHECK(kind, "Halfedge::set_vertex");
  DGP_CHECK_WRITABLE("Halfedge::set_vertex");
  DGP_CHECK_ARG(origin, ElementKind::Vertex, "Halfedge::set_vertex", false);
  mesh_->notify_write(kind, index_);
  mesh_->halfedges_[index_].vertex = origin.index();
}
inline void Halfedge::set_face(Face face) const {
  DGP_CHECK(kind, "Halfedge::set_face");
  DGP_CHECK_WRITABLE("Halfedge::set_face");
  DGP_CHECK_ARG(face, ElementKind::Face, "Halfedge::set_face", true);
  mesh_->notify_write(kind, index_);
  mesh_->halfedges_[index_].face = face.is_null() ? kNoIndex : face.index();
}

// --- Vertex ---
inline Halfedge Vertex::halfedge() const {
  DGP_CHECK(kind, "Vertex::halfedge");
  return {mesh_, mesh_->vertex_halfedge_[index_]};
}
inline glm::dvec3 Vertex::position() const {
  DGP_CHECK(kind, "Vertex::position");
  return mesh_->positions_[index_];
}
inline bool Vertex::is_isolated() const {
  DGP_CHECK(kind, "Vertex::is_isolated");
  return mesh_->vertex_halfedge_[index_] == kNoIndex;
}
inline bool Vertex::is_boundary() const {
  DGP_CHECK(kind, "Vertex::is_boundary");
  const Index h = mesh_->vertex_halfedge_[index_];
  return h != kNoIndex && mesh_->halfedges_[h].face == kNoIndex;
}
inline bool Vertex::is_erased() const { return mesh_->is_erased(kind, index_); }
inline OutgoingRange Vertex::outgoing() const { return OutgoingRange(halfedge()); }
inline IncomingRange Vertex::incoming() const { return IncomingRange(halfedge()); }
inline NeighborRange Vertex::neighbors() const { return NeighborRange(halfedge()); }
inline VertexFaceRange Vertex::faces() const { return VertexFaceRange(halfedge()); }
inline VertexEdgeRange Vertex::edges() const { return VertexEdgeRange(halfedge()); }
inline void Vertex::set_halfedge(Halfedge h) const {
  DGP_CHECK(kind, "Vertex::set_halfedge");
  DGP_CHECK_WRITABLE("Vertex::set_halfedge");
  DGP_CHECK_ARG(h, ElementKind::Halfedge, "Vertex::set_halfedge", true);
  mesh_->notify_write(kind, index_);
  mesh_->vertex_halfedge_[index_] = h.is_null() ? kNoIndex : h.index();
}
inline void Vertex::set_position(const glm::dvec3& p) const {
  DGP_CHECK(kind, "Vertex::set_position");
  DGP_CHECK_WRITABLE("Vertex::set_position");
  mesh_->notify_position_write(index_);
  mesh_->positions_[index_] = p;
}

// --- Edge ---
inline Halfedge Edge::halfedge() const {
  DGP_CHECK(kind, "Edge::halfedge");
  return {mesh_, 2 * index_};
}
inline Vertex Edge::v0() const { return halfedge().vertex(); }
inline Vertex Edge::v1() const { return halfedge().tip(); }
inline bool Edge::is_boundary() const {
  const Halfedge h = halfedge();
  return h.is_boundary() || h.twin().is_boundary();
}
inline bool Edge::is_erased() const { return mesh_->is_erased(kind, index_); }

// --- Face ---
inline Halfedge Face::halfedge() const {
  DGP_CHECK(kind, "Face::halfedge");
  return {mesh_, mesh_->face_halfedge_[index_]};
}
inline bool Face::is_erased() const { return mesh_->is_erased(kind, index_); }
inline LoopRange Face::halfedges() const { return LoopRange(halfedge()); }
inline LoopVertexRange Face::vertices() const { return LoopVertexRange(halfedge()); }
inline LoopEdgeRange Face::edges() const { return LoopEdgeRange(halfedge()); }
inline AdjacentFaceRange Face::faces() const { return AdjacentFaceRange(halfedge()); }
inline bool Face::is_triangle() const {
  const Halfedge h = halfedge();
  return h.next().next().next() == h;
}
inline void Face::set_halfedge(Halfedge h) const {
  DGP_CHECK(kind, "Face::set_halfedge");
  DGP_CHECK_WRITABLE("Face::set_halfedge");
  DGP_CHECK_ARG(h, ElementKind::Halfedge, "Face::set_halfedge", false);
  mesh_->notify_write(kind, index_);
  mesh_->face_halfedge_[index_] = h.index();
}

// --- Mesh ---
inline void Mesh::check_writable(const char* call) const {
  if (frozen_.any()) detail::throw_frozen(call);
}
inline VertexRange Mesh::vertices() { return VertexRange(this); }
inline HalfedgeRange Mesh::halfedges() { return HalfedgeRange(this); }
inline EdgeRange Mesh::edges() { return EdgeRange(this); }
inline FaceRange Mesh::faces() { return FaceRange(this); }
inline VertexRange Mesh::vertices() const { return VertexRange(const_cast<Mesh*>(this)); }
inline HalfedgeRange Mesh::halfedges() const { return HalfedgeRange(const_cast<Mesh*>(this)); }
inline EdgeRange Mesh::edges() const { return EdgeRange(const_cast<Mesh*>(this)); }
inline FaceRange Mesh::faces() const { return FaceRange(const_cast<Mesh*>(this)); }

inline std::size_t Mesh::slots(ElementKind kind) const {
  switch (kind) {
    case ElementKind::Vertex: return vertex_slots();
    case ElementKind::Halfedge: return halfedge_slots();
    case ElementKind::Edge: return edge_slots();
    case ElementKind::Face: return face_slots();
  }
  return 0;
}
inline bool Mesh::is_erased(ElementKind kind, Index i) const {
  switch (kind) {
    case ElementKind::Vertex: return vertex_halfedge_[i] == kErased;
    case ElementKind::Halfedge: return halfedges_[i].vertex == kErased;
    case ElementKind::Edge: return halfedges_[2 * i].vertex == kErased;
    case ElementKind::Face: return face_halfedge_[i] == kErased;
  }
  return false;
}

// --- Attributes ---
template <class H, class T>
MeshData<H, T>::MeshData(Mesh& mesh, const T& init)
    : mesh_(&mesh), data_(std::make_shared<detail::AttributeArray<T>>(mesh.slots(H::kind), init)) {
  mesh.attributes(H::kind).add(data_);
}
template <class H, class T>
MeshData<H, T>::MeshData(const MeshData& other) : mesh_(other.mesh_) {
  if (!other.data_) return;
  data_ = std::make_shared<detail::AttributeArray<T>>(*other.data_);
  mesh_->attributes(H::kind).add(data_);
}
template <class H, class T>
MeshData<H, T>& MeshData<H, T>::operator=(const MeshData& other) {
  if (this != &other) *this = MeshData(other);
  return *this;
}

}  // namespace dgp
