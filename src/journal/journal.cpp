// The writer's side of the journal: recording through the MeshObserver hooks, committing
// steps, and moving the writer's mesh along them.
#include "journal/journal.h"

#include <iterator>
#include <string>

#include "journal/delta.h"
#include "mesh/errors.h"

namespace dgp {
namespace {

constexpr int kVertexSet = 0, kHalfedgeSet = 1, kFaceSet = 2;

const Mesh& unobserved(const Mesh& mesh) {
  if (mesh.observer() != nullptr)
    throw InvalidInput("Journal: the mesh already has an observer (another journal?)");
  return mesh;
}

// Whether record i is touched for the first time in this step. A local operation touches a
// handful of records, and scanning those is cheaper than a cache miss in the stamp array;
// from kScan records on, the epoch set (seeded once with them) keeps large steps O(1).
// Before scanning, a 64-bit filter on the index's low bits answers most first touches at
// once: a setter calls this for every write, several times per record, so it is on the
// journal's hottest path.
template <class Record>
bool first_touch(const std::vector<RecordImage<Record>>& pending, detail::EpochSet& seen,
                 std::uint64_t& filter, Index i) {
  constexpr std::size_t kScan = 16;
  if (pending.size() >= kScan) return seen.insert(i);
  const std::uint64_t bit = std::uint64_t(1) << (i & 63u);
  const bool maybe_seen = (filter & bit) != 0;
  filter |= bit;
  if (maybe_seen) {
    // Newest first: an operation writes a record several times in a row (next, then prev).
    for (auto image = pending.rbegin(); image != pending.rend(); ++image)
      if (image->index == i) return false;
  }
  if (pending.size() + 1 == kScan) {
    for (const RecordImage<Record>& image : pending) seen.insert(image.index);
    seen.insert(i);
  }
  return true;
}

}  // namespace

Journal::Journal(Mesh& mesh) : mesh_(&mesh), initial_(unobserved(mesh)) {
  mesh.set_observer(this);
  begin_step();
}

Journal::~Journal() {
  if (mesh_->observer() == this) mesh_->set_observer(nullptr);
}

// --- recording ---

void Journal::begin_step() {
  pending_.halfedges.clear();  // keeps the capacity: no allocation per step
  pending_.vertices.clear();
  pending_.faces.clear();
  pending_.before = sizes_of(*mesh_);
  for (auto& set : seen_) set.clear();
  for (auto& filter : filter_) filter = 0;
}

// Records at or beyond the step's starting sizes were allocated in it: they have no
// before-image, and their after-images are read at commit.
inline void Journal::save_halfedge(Index h) {
  if (h < 2 * pending_.before.edges &&
      first_touch(pending_.halfedges, seen_[kHalfedgeSet], filter_[kHalfedgeSet], h))
    pending_.halfedges.push_back({h, mesh_->halfedge_record(h), {}});
}

void Journal::before_write(ElementKind kind, Index i) {
  switch (kind) {
    case ElementKind::Halfedge: save_halfedge(i); return;
    case ElementKind::Edge:
      save_halfedge(2 * i);
      save_halfedge(2 * i + 1);
      return;
    case ElementKind::Vertex:
      if (i < pending_.before.vertices &&
          first_touch(pending_.vertices, seen_[kVertexSet], filter_[kVertexSet], i))
        pending_.vertices.push_back(
            {i, {mesh_->vertex_halfedge(i), mesh_->vertex_position(i)}, {}});
      return;
    case ElementKind::Face:
      if (i < pending_.before.faces &&
          first_touch(pending_.faces, seen_[kFaceSet], filter_[kFaceSet], i))
        pending_.faces.push_back({i, mesh_->face_halfedge(i), {}});
      return;
  }
}

// Nothing to save: commit finds allocated records by comparing sizes.
void Journal::after_allocate(ElementKind, Index) {}

bool Journal::has_pending_changes() const {
  return pending_.records() > 0 || sizes_of(*mesh_) != pending_.before;
}

void Journal::discard_pending() {
  detail::apply_delta(*mesh_, detail::pack_delta(pending_, *mesh_), false, nullptr);
  begin_step();
}

// --- committing ---

std::size_t Journal::commit(std::string label, StepKind kind, std::vector<ElementRef> focus,
                            StepStatus status, std::string message) {
  auto step = std::make_shared<Step>();
  step->label = std::move(label);
  step->kind = kind;
  step->focus = std::move(focus);
  step->status = status;
  step->message = std::move(message);
  step->delta = detail::pack_delta(pending_, *mesh_);
  publish(std::move(step));
  begin_step();
  return cursor_;
}

void Journal::publish(StepPtr step) {
  std::vector<StepPtr> dropped;  // the redo future, freed after unlocking
  {
    std::lock_guard lock(mutex_);
    const auto first = steps_.begin() + std::ptrdiff_t(cursor_);
    dropped.assign(std::make_move_iterator(first), std::make_move_iterator(steps_.end()));
    steps_.erase(first, steps_.end());
    for (const StepPtr& s : dropped) bytes_ -= s->bytes();
    bytes_ += step->bytes();
    steps_.push_back(std::move(step));
  }
  cursor_ = steps_.size();
}

void Journal::commit_if_pending() {
  if (has_pending_changes()) commit("uncommitted changes", StepKind::Explicit);
}

// Garbage collection and assignment rewrite every record: the step holds whole-array images.
void Journal::before_whole_mesh_write(WholeMeshWrite) {
  commit_if_pending();
  detail::snapshot(pending_, *mesh_);
}

void Journal::after_whole_mesh_write(WholeMeshWrite what) {
  const bool collected = what == WholeMeshWrite::GarbageCollection;
  auto step = std::make_shared<Step>();
  step->label = collected ? "garbage collection" : "mesh replaced";
  step->kind = collected ? StepKind::GarbageCollection : StepKind::Explicit;
  step->delta = detail::pack_delta(pending_, *mesh_);
  publish(std::move(step));
  pending_ = detail::PendingDelta{};  // gives back the whole-array capacity
  begin_step();
}

// --- navigation (writer) ---

// The writer is the only thread that changes steps_, so it reads it without the lock.
void Journal::move_to(std::size_t target) {
  for (; cursor_ < target; ++cursor_)
    detail::apply_delta(*mesh_, steps_[cursor_]->delta, true, nullptr);
  for (; cursor_ > target; --cursor_)
    detail::apply_delta(*mesh_, steps_[cursor_ - 1]->delta, false, nullptr);
  begin_step();
}

bool Journal::undo() {
  commit_if_pending();
  if (cursor_ == 0) return false;
  move_to(cursor_ - 1);
  return true;
}

bool Journal::redo() {
  commit_if_pending();
  if (cursor_ == steps_.size()) return false;
  move_to(cursor_ + 1);
  return true;
}

void Journal::seek(std::size_t step) {
  commit_if_pending();
  if (step > steps_.size())
    throw InvalidInput("Journal::seek: step " + std::to_string(step) +
                       " is beyond the last step (" + std::to_string(steps_.size()) + ")");
  move_to(step);
}

bool Journal::next(StepKind kind) {
  commit_if_pending();
  const auto k = detail::find_step(steps_, cursor_, kind, true);
  if (k) move_to(*k);
  return k.has_value();
}

bool Journal::previous(StepKind kind) {
  commit_if_pending();
  const auto k = detail::find_step(steps_, cursor_, kind, false);
  if (k) move_to(*k);
  return k.has_value();
}

// --- queries (any thread) ---

std::size_t Journal::size() const {
  std::lock_guard lock(mutex_);
  return steps_.size();
}

StepPtr Journal::step(std::size_t k) const {
  std::lock_guard lock(mutex_);
  if (k == 0 || k > steps_.size())
    throw InvalidInput("Journal::step: step " + std::to_string(k) +
                       " does not exist (steps are 1.." + std::to_string(steps_.size()) + ")");
  return steps_[k - 1];
}

std::size_t Journal::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace dgp
