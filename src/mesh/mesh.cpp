#include "mesh/mesh.h"

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>

#include "mesh/big_array.h"

namespace dgp {

// --- names ---

const char* kind_name(ElementKind kind) {
  switch (kind) {
    case ElementKind::Vertex: return "vertex";
    case ElementKind::Halfedge: return "halfedge";
    case ElementKind::Edge: return "edge";
    case ElementKind::Face: return "face";
  }
  return "element";
}

char kind_prefix(ElementKind kind) { return "vhef"[int(kind)]; }

std::string element_name(ElementKind kind, Index index) {
  if (index == kNoIndex) return std::string(1, kind_prefix(kind)) + "-";
  if (index == kErased) return std::string(1, kind_prefix(kind)) + "(erased-marker)";
  return kind_prefix(kind) + std::to_string(index);
}

namespace {
template <class H>
std::string handle_name(const H& h) {
  std::string name = element_name(H::kind, h.index());
  const Mesh* mesh = h.mesh();
  if (mesh && h.index() < mesh->slots(H::kind) && mesh->is_erased(H::kind, h.index()))
    name += "(erased)";
  return name;
}
}  // namespace

std::string to_string(Vertex v) { return handle_name(v); }
std::string to_string(Halfedge h) { return handle_name(h); }
std::string to_string(Edge e) { return handle_name(e); }
std::string to_string(Face f) { return handle_name(f); }

// --- checks ---

namespace detail {

void throw_orbit_not_closed(Halfedge start, const char* what) {
  throw TopologyError(std::string("orbit: the ") + what + " starting at " + to_string(start) +
                      " does not close (the mesh is broken; run validate())");
}

void throw_frozen(const char* call) {
  throw FrozenMesh(std::string(call) +
                   " on a frozen mesh (it is read-only here: only queries may run on it)");
}

void check_handle(const Handle& h, ElementKind kind, const char* call) {
  if (h.mesh() == nullptr || h.index() == kNoIndex)
    throw InvalidHandle(std::string(call) + ": called on a null " + kind_name(kind));
  h.mesh()->check(h, kind, call);
}

void check_argument(const Mesh* mesh, const Handle& arg, ElementKind kind, const char* call,
                    bool null_allowed) {
  if (arg.is_null()) {
    if (null_allowed) return;
    throw InvalidHandle(std::string(call) + ": argument is a null " + kind_name(kind));
  }
  if (arg.mesh() != mesh)
    throw InvalidHandle(std::string(call) + ": argument " + element_name(kind, arg.index()) +
                        " belongs to another mesh");
  mesh->check(arg, kind, call);
}

void AttributeRegistry::resize_live(std::size_t n) {
  std::erase_if(arrays_, [](const auto& weak) { return weak.expired(); });
  for (const auto& weak : arrays_)
    if (auto array = weak.lock()) array->resize(n);
}

void AttributeRegistry::compact_all(const std::vector<Index>& old_to_new, std::size_t n) {
  std::erase_if(arrays_, [](const auto& weak) { return weak.expired(); });
  for (const auto& weak : arrays_)
    if (auto array = weak.lock()) array->compact(old_to_new, n);
}

}  // namespace detail

// The element's name is built only on the way to a throw: this runs on every checked use.
void Mesh::check(const detail::Handle& h, ElementKind kind, const char* call) const {
  const std::size_t n = slots(kind);
  if (h.index() >= n)
    throw InvalidHandle(std::string(call) + ": " + element_name(kind, h.index()) +
                        " is out of range (the mesh has " + std::to_string(n) + " " +
                        kind_name(kind) + " slots)");
  if (is_erased(kind, h.index()))
    throw InvalidHandle(std::string(call) + ": " + element_name(kind, h.index()) +
                        "(erased) was erased");
}

// --- degrees ---

int Vertex::degree() const {
  int n = 0;
  for (Halfedge h : outgoing()) n += !h.is_null();
  return n;
}

int Face::degree() const {
  int n = 0;
  for (Halfedge h : halfedges()) n += !h.is_null();
  return n;
}

// --- copying ---

Mesh::Mesh(const Mesh& other)
    : halfedges_(other.halfedges_),
      vertex_halfedge_(other.vertex_halfedge_),
      positions_(other.positions_),
      face_halfedge_(other.face_halfedge_) {
  std::copy(std::begin(other.erased_), std::end(other.erased_), std::begin(erased_));
}

template <class Replace>
void Mesh::replace_storage(Replace replace) {
  if (observer_) observer_->before_whole_mesh_write(WholeMeshWrite::Replacement);
  replace();
  if (observer_) observer_->after_whole_mesh_write(WholeMeshWrite::Replacement);
}

void Mesh::copy_storage(const Mesh& other) {
  halfedges_ = other.halfedges_;
  vertex_halfedge_ = other.vertex_halfedge_;
  positions_ = other.positions_;
  face_halfedge_ = other.face_halfedge_;
  std::copy(std::begin(other.erased_), std::end(other.erased_), std::begin(erased_));
  for (auto& registry : registries_) registry = detail::AttributeRegistry();
  for (int k = 0; k < 4; ++k) registries_[k].resize_all(slots(ElementKind(k)));
}

void Mesh::take_storage(Mesh& other) {
  halfedges_ = std::exchange(other.halfedges_, {});
  vertex_halfedge_ = std::exchange(other.vertex_halfedge_, {});
  positions_ = std::exchange(other.positions_, {});
  face_halfedge_ = std::exchange(other.face_halfedge_, {});
  std::copy(std::begin(other.erased_), std::end(other.erased_), std::begin(erased_));
  std::fill(std::begin(other.erased_), std::end(other.erased_), 0);
  for (int k = 0; k < 4; ++k) registries_[k] = std::move(other.registries_[k]);
}

Mesh& Mesh::operator=(const Mesh& other) {
#ifdef DGP_CHECKED
  check_writable("Mesh::operator=");
#endif
  if (this == &other) return *this;
  replace_storage([&] { copy_storage(other); });
  return *this;
}

// An observed or frozen mesh is copied: its observer (a journal, an Ops) would not see its
// storage go, and a frozen one must not change.
Mesh::Mesh(Mesh&& other) noexcept {
  if (other.observer_ || other.is_frozen())
    copy_storage(other);
  else
    take_storage(other);
}

Mesh& Mesh::operator=(Mesh&& other) {
#ifdef DGP_CHECKED
  check_writable("Mesh::operator=");
#endif
  if (this == &other) return *this;
  if (other.observer_ || other.is_frozen()) return *this = other;
  replace_storage([&] { take_storage(other); });
  return *this;
}

// --- queries ---

bool Mesh::has_garbage() const { return erased_[0] + erased_[2] + erased_[3] > 0; }

std::vector<Halfedge> Mesh::boundary_loops() const {
  std::vector<bool> seen(halfedges_.size(), false);
  std::vector<Halfedge> loops;
  for (Index h = 0; h < halfedges_.size(); ++h) {
    if (seen[h] || is_erased(ElementKind::Halfedge, h) || halfedges_[h].face != kNoIndex) continue;
    loops.push_back(halfedge(h));
    for (Halfedge g : LoopRange(halfedge(h))) seen[g.index()] = true;
  }
  return loops;
}

// --- allocation ---

Vertex Mesh::new_vertex(const glm::dvec3& position) {
#ifdef DGP_CHECKED
  check_writable("Mesh::new_vertex");
#endif
  const Index v = Index(vertex_halfedge_.size());
  vertex_halfedge_.push_back(kNoIndex);
  positions_.push_back(position);
  registries_[int(ElementKind::Vertex)].resize_all(vertex_halfedge_.size());
  if (observer_) observer_->after_allocate(ElementKind::Vertex, v);
  return {this, v};
}

Halfedge Mesh::new_edge(Vertex from, Vertex to) {
#ifdef DGP_CHECKED
  check_writable("Mesh::new_edge");
  detail::check_argument(this, from, ElementKind::Vertex, "Mesh::new_edge", false);
  detail::check_argument(this, to, ElementKind::Vertex, "Mesh::new_edge", false);
#endif
  const Index h = Index(halfedges_.size());
  halfedges_.push_back({kNoIndex, kNoIndex, from.index(), kNoIndex});
  halfedges_.push_back({kNoIndex, kNoIndex, to.index(), kNoIndex});
  registries_[int(ElementKind::Halfedge)].resize_all(halfedges_.size());
  registries_[int(ElementKind::Edge)].resize_all(halfedges_.size() / 2);
  if (observer_) observer_->after_allocate(ElementKind::Edge, h / 2);
  return {this, h};
}

Face Mesh::new_face() {
#ifdef DGP_CHECKED
  check_writable("Mesh::new_face");
#endif
  const Index f = Index(face_halfedge_.size());
  face_halfedge_.push_back(kNoIndex);
  registries_[int(ElementKind::Face)].resize_all(face_halfedge_.size());
  if (observer_) observer_->after_allocate(ElementKind::Face, f);
  return {this, f};
}

void Mesh::reserve(std::size_t vertices, std::size_t edges, std::size_t faces) {
#ifdef DGP_CHECKED
  check_writable("Mesh::reserve");
#endif
  // In 2 MB pages: a subdivision level fills tens of MB of fresh storage, and on 4 KB pages
  // its page faults were a quarter of the time.
  detail::reserve_huge(vertex_halfedge_, vertices);
  detail::reserve_huge(positions_, vertices);
  detail::reserve_huge(halfedges_, 2 * edges);
  detail::reserve_huge(face_halfedge_, faces);
}

void Mesh::adopt_storage(std::vector<HalfedgeRecord> halfedges, std::vector<Index> vertex_halfedge,
                         std::vector<glm::dvec3> positions, std::vector<Index> face_halfedge) {
#ifdef DGP_CHECKED
  check_writable("Mesh::adopt_storage");
#endif
  replace_storage([&] {
    halfedges_ = std::move(halfedges);
    vertex_halfedge_ = std::move(vertex_halfedge);
    positions_ = std::move(positions);
    face_halfedge_ = std::move(face_halfedge);
    std::fill(std::begin(erased_), std::end(erased_), 0);
    for (int k = 0; k < 4; ++k) registries_[k].resize_all(slots(ElementKind(k)));
  });
}

// --- erasure ---

void Mesh::erase(Vertex v) {
#ifdef DGP_CHECKED
  check_writable("Mesh::erase");
  detail::check_argument(this, v, ElementKind::Vertex, "Mesh::erase", false);
#endif
  notify_write(ElementKind::Vertex, v.index());
  vertex_halfedge_[v.index()] = kErased;
  ++erased_[int(ElementKind::Vertex)];
}

void Mesh::erase(Edge e) {
#ifdef DGP_CHECKED
  check_writable("Mesh::erase");
  detail::check_argument(this, e, ElementKind::Edge, "Mesh::erase", false);
#endif
  for (Index h : {2 * e.index(), 2 * e.index() + 1}) {
    notify_write(ElementKind::Halfedge, h);
    halfedges_[h].vertex = kErased;
  }
  ++erased_[int(ElementKind::Edge)];
}

void Mesh::erase(Face f) {
#ifdef DGP_CHECKED
  check_writable("Mesh::erase");
  detail::check_argument(this, f, ElementKind::Face, "Mesh::erase", false);
#endif
  notify_write(ElementKind::Face, f.index());
  face_halfedge_[f.index()] = kErased;
  ++erased_[int(ElementKind::Face)];
}

// --- raw restores (journal) ---

void Mesh::restore_halfedge(Index h, const HalfedgeRecord& record) {
#ifdef DGP_CHECKED
  check_writable("Mesh::restore_halfedge");
#endif
  const bool was = halfedges_[h].vertex == kErased, is = record.vertex == kErased;
  halfedges_[h] = record;
  if ((h & 1) == 0) erased_[2] += std::size_t(is) - std::size_t(was);
}

void Mesh::restore_vertex(Index v, Index halfedge, const glm::dvec3& position) {
#ifdef DGP_CHECKED
  check_writable("Mesh::restore_vertex");
#endif
  const bool was = vertex_halfedge_[v] == kErased, is = halfedge == kErased;
  vertex_halfedge_[v] = halfedge;
  positions_[v] = position;
  erased_[0] += std::size_t(is) - std::size_t(was);
}

void Mesh::restore_face(Index f, Index halfedge) {
#ifdef DGP_CHECKED
  check_writable("Mesh::restore_face");
#endif
  const bool was = face_halfedge_[f] == kErased, is = halfedge == kErased;
  face_halfedge_[f] = halfedge;
  erased_[3] += std::size_t(is) - std::size_t(was);
}

void Mesh::restore_sizes(std::size_t vertices, std::size_t edges, std::size_t faces) {
#ifdef DGP_CHECKED
  check_writable("Mesh::restore_sizes");
#endif
  // Only the slots removed by a shrink can change the erased counts: O(size change).
  for (std::size_t v = vertices; v < vertex_halfedge_.size(); ++v)
    erased_[0] -= vertex_halfedge_[v] == kErased;
  for (std::size_t e = edges; e < halfedges_.size() / 2; ++e)
    erased_[2] -= halfedges_[2 * e].vertex == kErased;
  for (std::size_t f = faces; f < face_halfedge_.size(); ++f)
    erased_[3] -= face_halfedge_[f] == kErased;
  vertex_halfedge_.resize(vertices, kNoIndex);
  positions_.resize(vertices);
  halfedges_.resize(2 * edges);
  face_halfedge_.resize(faces, kNoIndex);
  for (int k = 0; k < 4; ++k) registries_[k].resize_all(slots(ElementKind(k)));
}

}  // namespace dgp
