#pragma once
// The step journal: attached to a mesh, it records the before- and after-image of every
// record a step touches plus the array sizes, so its cost is proportional to what changed.
// Any step can then be reached: undo, redo, seek(k), next/previous phase or iteration.
//
// One writer and one reader may use it at once: the writer (an algorithm through Ops)
// records on its mesh; a Journal::Reader keeps its own copy of the mesh and seeks it
// along the committed steps while the writer appends.
//
// Example:
//   Journal journal(mesh);            // starts recording
//   ... mesh changes ...
//   journal.commit("flip e12", StepKind::Operation, {{ElementKind::Edge, 12}});
//   journal.undo();                   // the mesh is as before the flip

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace dgp {

enum class StepKind { Operation, Phase, Iteration, Explicit, GarbageCollection };
const char* step_kind_name(StepKind kind);

enum class StepStatus { Unchecked, Valid, Invalid };

struct ElementRef {
  ElementKind kind;
  Index index;
  bool operator==(const ElementRef&) const = default;
};

struct Sizes {
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool operator==(const Sizes&) const = default;
};

// Before and after images of the records one step touched.
struct StepDelta {
  struct HalfedgeImage { Index index; HalfedgeRecord before, after; };
  struct VertexImage { Index index; Index halfedge_before, halfedge_after;
                       glm::dvec3 position_before, position_after; };
  struct FaceImage { Index index; Index halfedge_before, halfedge_after; };
  std::vector<HalfedgeImage> halfedges;
  std::vector<VertexImage> vertices;
  std::vector<FaceImage> faces;
  Sizes before, after;
  std::size_t bytes() const;
};

struct Step {
  std::string label;  // "split e312 (len 1.41 > 1.33)"
  StepKind kind = StepKind::Explicit;
  std::vector<ElementRef> focus;  // elements to highlight, in the after-state's indices
  StepStatus status = StepStatus::Unchecked;
  std::string message;  // the validator's message when status is Invalid
  StepDelta delta;
};

class Journal final : public MeshObserver {
 public:
  explicit Journal(Mesh& mesh);  // attaches as the mesh's observer; the mesh must outlive it
  ~Journal() override;           // detaches
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Closes the changes made since the last commit as one step and returns its number
  // (steps are numbered from 1; step 0 is the initial state). [O(records touched)]
  std::size_t commit(std::string label, StepKind kind, std::vector<ElementRef> focus = {},
                     StepStatus status = StepStatus::Unchecked, std::string message = {});
  bool has_pending_changes() const;

  // Navigation of the writer's mesh. Pending (uncommitted) changes are committed first as
  // an Explicit step. Each returns false when there is nowhere to go.
  bool undo();
  bool redo();
  void seek(std::size_t step);  // 0 = initial state, size() = latest
  bool next(StepKind kind);     // forward to the next step of that kind
  bool previous(StepKind kind); // back to the previous step of that kind

  std::size_t size() const;     // committed steps
  std::size_t cursor() const;   // the step the writer's mesh shows
  Step step(std::size_t k) const;  // copy of step k (1-based), safe from the reader thread
  const Mesh& initial() const { return initial_; }
  std::size_t bytes() const;    // memory held by deltas

  // Keeps its own mesh copy and moves it along the committed steps. Thread-safe against
  // the writer's commit(); each Reader is used from one thread.
  class Reader {
   public:
    explicit Reader(const Journal& journal);  // starts at step 0 (the initial mesh)
    const Mesh& mesh() const { return mesh_; }
    std::size_t cursor() const { return cursor_; }
    void seek(std::size_t step);  // clamps to the committed steps
    std::size_t available() const;
    // Elements whose records changed in the last seek, for incremental redraws.
    const std::vector<ElementRef>& touched() const { return touched_; }

   private:
    const Journal* journal_;
    Mesh mesh_;
    std::size_t cursor_ = 0;
    std::vector<ElementRef> touched_;
  };

  // MeshObserver
  void before_write(ElementKind kind, Index index) override;
  void after_allocate(ElementKind kind, Index index) override;
  void before_garbage_collection() override;

 private:
  friend class Reader;
  void apply(Mesh& mesh, const StepDelta& delta, bool forward,
             std::vector<ElementRef>* touched) const;
  void commit_if_pending();
  void replay_to(std::size_t step);

  Mesh* mesh_;
  Mesh initial_;
  mutable std::mutex mutex_;  // guards steps_ against the reader
  std::vector<std::unique_ptr<Step>> steps_;
  std::size_t cursor_ = 0;
  bool replaying_ = false;
  // Pending step: which records were touched, with their before-images.
  std::vector<std::uint32_t> seen_[3];  // per record kind (vertex, halfedge, face): mark epoch
  std::uint32_t epoch_ = 1;
  StepDelta pending_;
};

}  // namespace dgp
