#pragma once
// The step journal: attached to a mesh, it records the before- and after-image of every
// record a step touches plus the array sizes, so its cost is proportional to what changed.
// Any step can then be reached: undo, redo, seek(k), next/previous phase or iteration.
//
// Like an editor's history, committing a new step while the mesh shows an earlier step
// (after undo or seek) drops the steps after it: the redo future is gone.
//
// Threads: one writer and any number of Readers, each Reader used from one thread. The
// writer (an algorithm through Ops) records on its mesh and is the only thread that calls
// the Journal's non-const members. A Journal::Reader keeps its own copy of the mesh and
// seeks it along the committed steps while the writer appends. Committed steps are
// immutable and shared (std::shared_ptr<const Step>), so a Reader keeps the steps its
// mesh went through alive even when the writer drops them, and can walk back across them.
//
// What is recorded: connectivity, positions and slot counts, i.e. what the setters,
// allocation, erase, garbage_collection() and assignment change. Attribute values are not
// recorded (navigation resizes attribute arrays but leaves their values as they are).
// Garbage collection and replacing the mesh wholesale (an assignment, adopt_storage) are
// committed by the journal as steps of their own, with whole-array images.
//
// Example:
//   Journal journal(mesh);            // starts recording
//   ... mesh changes through setters ...
//   journal.commit("flip e12", StepKind::Operation, {{ElementKind::Edge, 12}});
//   journal.undo();                   // the mesh is as before the flip
//   Journal::Reader reader(journal);  // in another thread: reader.seek(k); reader.mesh()

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace dgp {

// GarbageCollection steps are committed by the journal itself around garbage_collection(),
// and Explicit "mesh replaced" steps around an assignment of the whole mesh.
enum class StepKind : std::uint8_t { Operation, Phase, Iteration, Explicit, GarbageCollection };
const char* step_kind_name(StepKind kind);  // "operation", "phase", ... "garbage collection"

enum class StepStatus : std::uint8_t { Unchecked, Valid, Invalid };
const char* step_status_name(StepStatus status);  // "unchecked", "valid", "invalid"

struct ElementRef {
  ElementKind kind;
  Index index;
  bool operator==(const ElementRef&) const = default;
};

// Slot counts (erased slots included); a mesh has 2 * edges halfedge slots.
struct Sizes {
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool operator==(const Sizes&) const = default;
};
Sizes sizes_of(const Mesh& mesh);  // [O(1)]

// The storage of one vertex, as the journal saves it.
struct VertexRecord {
  Index halfedge = kNoIndex;
  glm::dvec3 position{0.0};
  bool operator==(const VertexRecord&) const = default;
};

// One record's images. `before` is meaningful only when index < the step's before-size
// (records allocated in the step have none), `after` only when index < its after-size
// (garbage collection drops slots).
template <class Record>
struct RecordImage {
  Index index;
  Record before, after;
};

class StepDelta;

namespace detail {
// The step being recorded: the before-images saved so far and the sizes it began at.
struct PendingDelta {
  std::vector<RecordImage<HalfedgeRecord>> halfedges;
  std::vector<RecordImage<VertexRecord>> vertices;
  std::vector<RecordImage<Index>> faces;
  Sizes before;
  std::size_t records() const { return halfedges.size() + vertices.size() + faces.size(); }
};
// Reads the after-images from `mesh`, adds the records allocated since pending.before and
// packs everything into one block [O(records)].
StepDelta pack_delta(const PendingDelta& pending, const Mesh& mesh);
}  // namespace detail

// Before and after images of the records one step touched, with the slot counts around it.
// A record appears at most once per kind. The images are PODs packed in one exactly sized
// block (one allocation per step, contiguous for seeking), read through spans.
class StepDelta {
 public:
  StepDelta() = default;
  std::span<const RecordImage<HalfedgeRecord>> halfedges() const;
  std::span<const RecordImage<VertexRecord>> vertices() const;
  std::span<const RecordImage<Index>> faces() const;  // the face's halfedge
  const Sizes& before() const { return before_; }
  const Sizes& after() const { return after_; }
  std::size_t records() const { return std::size_t(n_halfedges_) + n_vertices_ + n_faces_; }
  std::size_t bytes() const;  // heap memory held by the images [O(1)]

 private:
  friend StepDelta detail::pack_delta(const detail::PendingDelta& pending, const Mesh& mesh);
  std::unique_ptr<std::byte[]> data_;  // vertex images, then halfedge images, then face images
  std::uint32_t n_halfedges_ = 0, n_vertices_ = 0, n_faces_ = 0;
  Sizes before_, after_;
};

// One committed step. Published as std::shared_ptr<const Step>: immutable, move-only.
struct Step {
  std::string label;  // "split e312 (len 1.41 > 1.33)"
  StepKind kind = StepKind::Explicit;
  std::vector<ElementRef> focus;  // elements to highlight, in the after-state's indices
  StepStatus status = StepStatus::Unchecked;
  std::string message;  // the validator's message when status is Invalid
  StepDelta delta;
  std::size_t bytes() const;  // memory held by this step, itself included [O(1)]
};

namespace detail {
// A set of indices emptied in O(1): index i is in it when its stamp equals the epoch.
class EpochSet {
 public:
  // Adds i; returns false when it was already in the set [amortised O(1)].
  bool insert(Index i) {
    if (i >= stamp_.size()) stamp_.resize(std::size_t(i) + 1, 0);
    if (stamp_[i] == epoch_) return false;
    stamp_[i] = epoch_;
    return true;
  }
  void clear();  // [O(1), O(n) once every 2^32 clears]

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t epoch_ = 1;
};

// Distinct record elements (vertex, halfedge, face) in first-seen order.
class TouchedList {
 public:
  void add(ElementKind kind, Index i) {
    if (sets_[slot(kind)].insert(i)) list_.push_back({kind, i});
  }
  void clear();
  void drop_beyond(const Mesh& mesh);  // removes elements whose slot no longer exists
  const std::vector<ElementRef>& list() const { return list_; }

 private:
  static int slot(ElementKind kind) {
    return kind == ElementKind::Vertex ? 0 : kind == ElementKind::Face ? 2 : 1;
  }
  EpochSet sets_[3];
  std::vector<ElementRef> list_;
};
}  // namespace detail

using StepPtr = std::shared_ptr<const Step>;

class Journal final : public MeshObserver {
 public:
  // Attaches as the mesh's observer and copies it as the initial state (step 0) [O(mesh)].
  // The mesh must outlive the journal, and the journal its Readers.
  // \throw InvalidInput when the mesh already has an observer.
  explicit Journal(Mesh& mesh);
  ~Journal() override;  // detaches
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Closes the changes made since the last commit or navigation as one step (possibly
  // empty: a marker) and returns its number. Steps are numbered from 1; step 0 is the
  // initial state. Drops the steps after cursor() first. [O(records touched)]
  std::size_t commit(std::string label, StepKind kind, std::vector<ElementRef> focus = {},
                     StepStatus status = StepStatus::Unchecked, std::string message = {});
  bool has_pending_changes() const;  // [O(1)]
  // The step being recorded: the before-images saved so far (records allocated in it have
  // none) and the sizes it began at; lets Ops label direct writes [O(1)].
  const detail::PendingDelta& pending() const { return pending_; }
  // Puts the records touched since the last commit back, leaving no step. [O(records)]
  void discard_pending();

  // Navigation of the writer's mesh. Pending changes are first committed as an Explicit
  // step labelled "uncommitted changes". [O(records of the steps crossed)]
  bool undo();  // false at step 0
  bool redo();  // false at the latest step
  // \throw InvalidInput when step > size().
  void seek(std::size_t step);   // 0 = initial state, size() = latest
  bool next(StepKind kind);      // forward to the next step of that kind; false if none
  bool previous(StepKind kind);  // back to the previous step of that kind; false if none

  std::size_t size() const;                       // committed steps; any thread
  std::size_t cursor() const { return cursor_; }  // the step the writer's mesh shows; writer only
  // Step k (1-based); any thread. \throw InvalidInput unless 1 <= k <= size().
  StepPtr step(std::size_t k) const;
  const Mesh& initial() const { return initial_; }  // immutable; any thread
  std::size_t bytes() const;  // memory held by the committed steps [O(1)]; any thread

  // Keeps its own mesh copy and moves it along the committed steps, thread-safe against
  // the writer. If the writer dropped steps this reader's mesh shows, the next seek first
  // walks back over them to the last step the two histories share.
  class Reader {
   public:
    explicit Reader(const Journal& journal);  // at step 0, a copy of the initial mesh
    const Mesh& mesh() const { return mesh_; }
    std::size_t cursor() const { return cursor_; }
    // Steps known to this reader (the journal's count at its last seek).
    std::size_t size() const { return path_.size(); }
    std::size_t available() const { return journal_->size(); }  // the journal's count now
    // Catches up with the journal, then moves to `step` clamped to size().
    // [O(records of the steps crossed + new steps)]
    void seek(std::size_t step);
    bool next(StepKind kind);  // after catching up, as Journal::next; false if none
    bool previous(StepKind kind);
    const Step* current() const;            // the step mesh() shows; null at step 0
    const Step& step(std::size_t k) const;  // 1 <= k <= size(); \throw InvalidInput
    // Distinct vertices, halfedges and faces whose records the last seek (or next/previous)
    // rewrote and which still exist; slot-count changes show in mesh()'s *_slots().
    const std::vector<ElementRef>& touched() const { return touched_.list(); }

   private:
    void catch_up();
    void move_to(std::size_t step);

    const Journal* journal_;
    Mesh mesh_;
    std::size_t cursor_ = 0;
    std::vector<StepPtr> path_;  // this reader's copy of the journal's step list
    detail::TouchedList touched_;
  };

  // MeshObserver
  void before_write(ElementKind kind, Index index) override;
  void after_allocate(ElementKind kind, Index index) override;
  void before_position_write(Index vertex) override { before_write(ElementKind::Vertex, vertex); }
  void before_whole_mesh_write(WholeMeshWrite what) override;
  void after_whole_mesh_write(WholeMeshWrite what) override;

 private:
  void save_halfedge(Index h);
  void publish(StepPtr step);
  void commit_if_pending();
  void move_to(std::size_t step);
  void begin_step();

  Mesh* mesh_;
  const Mesh initial_;
  // Guards steps_ and bytes_. Only the writer changes them, so the writer reads them
  // without locking. An append may reallocate steps_, so Readers copy the pointers they
  // need under the lock; the Steps themselves never move and are immutable once published,
  // and shared ownership lets a Reader keep steps the writer drops (a new commit after undo).
  mutable std::mutex mutex_;
  std::vector<StepPtr> steps_;
  std::size_t bytes_ = 0;
  std::size_t cursor_ = 0;
  // The pending step (whole arrays while garbage_collection() or an assignment runs).
  detail::PendingDelta pending_;
  detail::EpochSet seen_[3];  // per record kind (vertex, halfedge, face): saved this step
  std::uint64_t filter_[3] = {0, 0, 0};  // per record kind: bit i % 64 set when i may be saved
};

}  // namespace dgp
