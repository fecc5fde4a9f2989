#pragma once
// Element handles: small values holding a mesh pointer and an index, in the style of
// geometry-central. A default-constructed handle is the null handle.
//
// Example: for (Halfedge h : v.outgoing()) { Vertex w = h.tip(); ... }

#include <compare>
#include <cstdint>
#include <functional>
#include <string>

#include <glm/vec3.hpp>

namespace dgp {

using Index = std::uint32_t;
inline constexpr Index kNoIndex = 0xffffffffu;  // "not set" (boundary face, isolated vertex)
inline constexpr Index kErased = 0xfffffffeu;   // marks a record erased until garbage collection

enum class ElementKind : std::uint8_t { Vertex, Halfedge, Edge, Face };
const char* kind_name(ElementKind kind);  // "vertex", "halfedge", ...
char kind_prefix(ElementKind kind);       // 'v', 'h', 'e', 'f'

class Mesh;
class Vertex;
class Halfedge;
class Edge;
class Face;

namespace detail {
template <class Step, class Map>
class Orbit;
struct ToSelf;
struct ToTip;
struct ToVertex;
struct ToFace;
struct ToEdge;
struct ToTwin;
struct ToTwinFace;
struct NextStep;
struct RotateStep;

// Common part of every handle: identity, comparison, printing.
class Handle {
 public:
  constexpr Handle() = default;
  constexpr Handle(Mesh* mesh, Index index) : mesh_(mesh), index_(index) {}

  Index index() const { return index_; }
  Mesh* mesh() const { return mesh_; }
  bool is_null() const { return mesh_ == nullptr || index_ == kNoIndex; }
  explicit operator bool() const { return !is_null(); }
  auto operator<=>(const Handle&) const = default;

 protected:
  Mesh* mesh_ = nullptr;
  Index index_ = kNoIndex;
};
}  // namespace detail

using OutgoingRange = detail::Orbit<detail::RotateStep, detail::ToSelf>;
using IncomingRange = detail::Orbit<detail::RotateStep, detail::ToTwin>;
using NeighborRange = detail::Orbit<detail::RotateStep, detail::ToTip>;
using VertexFaceRange = detail::Orbit<detail::RotateStep, detail::ToFace>;
using VertexEdgeRange = detail::Orbit<detail::RotateStep, detail::ToEdge>;
using LoopRange = detail::Orbit<detail::NextStep, detail::ToSelf>;
using LoopVertexRange = detail::Orbit<detail::NextStep, detail::ToVertex>;
using LoopEdgeRange = detail::Orbit<detail::NextStep, detail::ToEdge>;
using AdjacentFaceRange = detail::Orbit<detail::NextStep, detail::ToTwinFace>;

class Halfedge : public detail::Handle {
 public:
  using Handle::Handle;
  static constexpr ElementKind kind = ElementKind::Halfedge;

  Halfedge twin() const;  // the opposite halfedge of the same edge
  Halfedge next() const;  // next halfedge around the face (or boundary loop)
  Halfedge prev() const;  // previous halfedge around the face (or boundary loop)
  Vertex vertex() const;  // origin
  Vertex tip() const;     // destination, twin().vertex()
  Edge edge() const;
  Face face() const;         // null on a boundary halfedge
  bool is_boundary() const;  // has no face
  bool is_erased() const;

  // Setters: the only way to write connectivity. set_next(n) also sets n's prev to this.
  void set_next(Halfedge next) const;
  void set_vertex(Vertex origin) const;
  void set_face(Face face) const;  // a null Face makes this a boundary halfedge

  auto operator<=>(const Halfedge&) const = default;
};

class Vertex : public detail::Handle {
 public:
  using Handle::Handle;
  static constexpr ElementKind kind = ElementKind::Vertex;

  Halfedge halfedge() const;  // outgoing; on the boundary, the outgoing boundary halfedge
  glm::dvec3 position() const;
  bool is_boundary() const;  // O(1): its halfedge is a boundary halfedge
  bool is_isolated() const;  // has no halfedge
  bool is_erased() const;
  int degree() const;  // number of outgoing halfedges [O(degree)]

  // Example: for (Halfedge h : v.outgoing()) { ... }  (clockwise, via twin().next())
  OutgoingRange outgoing() const;
  IncomingRange incoming() const;
  NeighborRange neighbors() const;
  VertexFaceRange faces() const;  // skips the boundary gap
  VertexEdgeRange edges() const;

  void set_halfedge(Halfedge h) const;
  void set_position(const glm::dvec3& p) const;

  auto operator<=>(const Vertex&) const = default;
};

class Edge : public detail::Handle {
 public:
  using Handle::Handle;
  static constexpr ElementKind kind = ElementKind::Edge;

  Halfedge halfedge() const;  // the even halfedge 2e; its twin is 2e+1
  Vertex v0() const;          // halfedge().vertex()
  Vertex v1() const;          // halfedge().tip()
  bool is_boundary() const;   // one of its halfedges has no face
  bool is_erased() const;

  auto operator<=>(const Edge&) const = default;
};

class Face : public detail::Handle {
 public:
  using Handle::Handle;
  static constexpr ElementKind kind = ElementKind::Face;

  Halfedge halfedge() const;
  int degree() const;  // number of corners [O(degree)]
  bool is_triangle() const;
  bool is_erased() const;

  // Example: for (Vertex v : f.vertices()) { ... }  (counter-clockwise, via next())
  LoopRange halfedges() const;
  LoopVertexRange vertices() const;
  LoopEdgeRange edges() const;
  AdjacentFaceRange faces() const;  // neighbouring faces across edges, skipping the boundary

  void set_halfedge(Halfedge h) const;

  auto operator<=>(const Face&) const = default;
};

// "v12", "h80", "e5", "f3"; erased elements print as "v12(erased)", null as "v-".
std::string to_string(Vertex v);
std::string to_string(Halfedge h);
std::string to_string(Edge e);
std::string to_string(Face f);
std::string element_name(ElementKind kind, Index index);

}  // namespace dgp

template <>
struct std::hash<dgp::Vertex> {
  size_t operator()(dgp::Vertex v) const { return v.index(); }
};
template <>
struct std::hash<dgp::Halfedge> {
  size_t operator()(dgp::Halfedge h) const { return h.index(); }
};
template <>
struct std::hash<dgp::Edge> {
  size_t operator()(dgp::Edge e) const { return e.index(); }
};
template <>
struct std::hash<dgp::Face> {
  size_t operator()(dgp::Face f) const { return f.index(); }
};
