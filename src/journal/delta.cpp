// Record images: capturing them, writing them back, and the small types around them.
#include "journal/delta.h"

#include <algorithm>
#include <new>
#include <type_traits>

namespace dgp {

const char* step_kind_name(StepKind kind) {
  switch (kind) {
    case StepKind::Operation: return "operation";
    case StepKind::Phase: return "phase";
    case StepKind::Iteration: return "iteration";
    case StepKind::Explicit: return "explicit";
    case StepKind::GarbageCollection: return "garbage collection";
  }
  return "step";
}

const char* step_status_name(StepStatus status) {
  switch (status) {
    case StepStatus::Unchecked: return "unchecked";
    case StepStatus::Valid: return "valid";
    case StepStatus::Invalid: return "invalid";
  }
  return "status";
}

Sizes sizes_of(const Mesh& mesh) {
  return {mesh.vertex_slots(), mesh.edge_slots(), mesh.face_slots()};
}

namespace {
template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
// Heap bytes of a string: none while it fits the small-string buffer inside the object.
std::size_t string_bytes(const std::string& s) {
  return s.capacity() > std::string().capacity() ? s.capacity() + 1 : 0;
}
}  // namespace

std::size_t Step::bytes() const {
  return sizeof(Step) + string_bytes(label) + string_bytes(message) + vector_bytes(focus) +
         delta.bytes();
}

namespace detail {

void EpochSet::clear() {
  if (++epoch_ != 0) return;
  // Wrapped around: old stamps could now collide with new epochs.
  std::fill(stamp_.begin(), stamp_.end(), 0u);
  epoch_ = 1;
}

void TouchedList::clear() {
  for (auto& set : sets_) set.clear();
  list_.clear();
}

void TouchedList::drop_beyond(const Mesh& mesh) {
  std::erase_if(list_, [&](const ElementRef& e) { return e.index >= mesh.slots(e.kind); });
}

namespace {

// Per record kind: the element it is reported as, its slot count, and its raw restore.
template <class Record>
struct RecordKind;
template <>
struct RecordKind<HalfedgeRecord> {
  static constexpr ElementKind element = ElementKind::Halfedge;
  static std::size_t slots(const Sizes& s) { return 2 * s.edges; }
  static void write(Mesh& m, Index i, const HalfedgeRecord& r) { m.restore_halfedge(i, r); }
};
template <>
struct RecordKind<VertexRecord> {
  static constexpr ElementKind element = ElementKind::Vertex;
  static std::size_t slots(const Sizes& s) { return s.vertices; }
  static void write(Mesh& m, Index i, const VertexRecord& r) {
    m.restore_vertex(i, r.halfedge, r.position);
  }
};
template <>
struct RecordKind<Index> {
  static constexpr ElementKind element = ElementKind::Face;
  static std::size_t slots(const Sizes& s) { return s.faces; }
  static void write(Mesh& m, Index i, Index halfedge) { m.restore_face(i, halfedge); }
};

template <class Record>
void write_images(Mesh& mesh, std::span<const RecordImage<Record>> images, bool forward,
                  const Sizes& to, TouchedList* touched) {
  using Kind = RecordKind<Record>;
  const std::size_t limit = Kind::slots(to);
  for (const RecordImage<Record>& image : images) {
    if (image.index >= limit) continue;  // a slot that does not exist on this side
    Kind::write(mesh, image.index, forward ? image.after : image.before);
    if (touched) touched->add(Kind::element, image.index);
  }
}

// Copies the pending images with their after-images, then the records allocated since
// `before`, into raw storage at `out`. Returns one past the last image written.
template <class Record>
RecordImage<Record>* pack_images(const std::vector<RecordImage<Record>>& pending, const Mesh& mesh,
                                 const Sizes& before, const Sizes& after, std::byte* out) {
  using Kind = RecordKind<Record>;
  const std::size_t to = Kind::slots(after);
  auto* image = reinterpret_cast<RecordImage<Record>*>(out);
  for (const RecordImage<Record>& saved : pending) {
    RecordImage<Record>* written = new (image++) RecordImage<Record>(saved);
    if (written->index < to) written->after = read_record(mesh, *written);
  }
  for (std::size_t i = Kind::slots(before); i < to; ++i) {  // allocated: no before-image
    RecordImage<Record>* written = new (image++) RecordImage<Record>{Index(i), {}, {}};
    written->after = read_record(mesh, *written);
  }
  return image;
}

template <class Record>
std::size_t packed_count(const std::vector<RecordImage<Record>>& pending, const Sizes& before,
                         const Sizes& after) {
  const std::size_t from = RecordKind<Record>::slots(before), to = RecordKind<Record>::slots(after);
  return pending.size() + (to > from ? to - from : 0);
}

template <class Record>
void snapshot_images(std::vector<RecordImage<Record>>& images, const Mesh& mesh,
                     const Sizes& sizes) {
  const std::size_t n = RecordKind<Record>::slots(sizes);
  images.reserve(images.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    RecordImage<Record> image{Index(i), {}, {}};
    image.before = read_record(mesh, image);
    images.push_back(image);
  }
}

template <class Record>
std::span<const RecordImage<Record>> images_at(const std::byte* data, std::size_t offset,
                                               std::size_t n) {
  if (n == 0) return {};
  return {std::launder(reinterpret_cast<const RecordImage<Record>*>(data + offset)), n};
}

Sizes widest(const Sizes& a, const Sizes& b) {
  return {std::max(a.vertices, b.vertices), std::max(a.edges, b.edges), std::max(a.faces, b.faces)};
}

void resize(Mesh& mesh, const Sizes& s) {
  if (sizes_of(mesh) != s) mesh.restore_sizes(s.vertices, s.edges, s.faces);
}

}  // namespace

void apply_delta(Mesh& mesh, const StepDelta& delta, bool forward, TouchedList* touched) {
  const Sizes& to = forward ? delta.after() : delta.before();
  // Grow first so every image has a slot, write, then shrink to the target sizes: the
  // same order serves steps that allocate and garbage collections that compact.
  const Sizes wide = widest(delta.before(), delta.after());
  resize(mesh, wide);
  write_images(mesh, delta.halfedges(), forward, to, touched);
  write_images(mesh, delta.vertices(), forward, to, touched);
  write_images(mesh, delta.faces(), forward, to, touched);
  resize(mesh, to);
}

void snapshot(PendingDelta& pending, const Mesh& mesh) {
  snapshot_images(pending.halfedges, mesh, pending.before);
  snapshot_images(pending.vertices, mesh, pending.before);
  snapshot_images(pending.faces, mesh, pending.before);
}

std::optional<std::size_t> find_step(const std::vector<StepPtr>& steps, std::size_t cursor,
                                     StepKind kind, bool forward) {
  if (forward) {
    for (std::size_t k = cursor + 1; k <= steps.size(); ++k)
      if (steps[k - 1]->kind == kind) return k;
  } else {
    for (std::size_t k = std::min(cursor, steps.size()); k > 1;) {
      --k;
      if (steps[k - 1]->kind == kind) return k;
    }
  }
  return std::nullopt;
}

StepDelta pack_delta(const PendingDelta& pending, const Mesh& mesh) {
  using HalfedgeImage = RecordImage<HalfedgeRecord>;
  using VertexImage = RecordImage<VertexRecord>;
  using FaceImage = RecordImage<Index>;
  static_assert(std::is_trivially_copyable_v<VertexImage> && alignof(VertexImage) == 8 &&
                sizeof(VertexImage) % alignof(HalfedgeImage) == 0 &&
                sizeof(HalfedgeImage) % alignof(FaceImage) == 0);
  StepDelta delta;
  delta.before_ = pending.before;
  delta.after_ = sizes_of(mesh);
  const Sizes &before = delta.before_, &after = delta.after_;
  delta.n_vertices_ = std::uint32_t(packed_count(pending.vertices, before, after));
  delta.n_halfedges_ = std::uint32_t(packed_count(pending.halfedges, before, after));
  delta.n_faces_ = std::uint32_t(packed_count(pending.faces, before, after));
  const std::size_t n = delta.bytes();
  if (n == 0) return delta;
  delta.data_ = std::make_unique_for_overwrite<std::byte[]>(n);
  std::byte* out = delta.data_.get();
  out = reinterpret_cast<std::byte*>(pack_images(pending.vertices, mesh, before, after, out));
  out = reinterpret_cast<std::byte*>(pack_images(pending.halfedges, mesh, before, after, out));
  pack_images(pending.faces, mesh, before, after, out);
  return delta;
}

}  // namespace detail

// The block holds the vertex images (8-aligned) first, then halfedge and face images.
std::size_t StepDelta::bytes() const {
  return n_vertices_ * sizeof(RecordImage<VertexRecord>) +
         n_halfedges_ * sizeof(RecordImage<HalfedgeRecord>) + n_faces_ * sizeof(RecordImage<Index>);
}

std::span<const RecordImage<VertexRecord>> StepDelta::vertices() const {
  return detail::images_at<VertexRecord>(data_.get(), 0, n_vertices_);
}

std::span<const RecordImage<HalfedgeRecord>> StepDelta::halfedges() const {
  return detail::images_at<HalfedgeRecord>(
      data_.get(), n_vertices_ * sizeof(RecordImage<VertexRecord>), n_halfedges_);
}

std::span<const RecordImage<Index>> StepDelta::faces() const {
  return detail::images_at<Index>(data_.get(),
                                  n_vertices_ * sizeof(RecordImage<VertexRecord>) +
                                      n_halfedges_ * sizeof(RecordImage<HalfedgeRecord>),
                                  n_faces_);
}

}  // namespace dgp
