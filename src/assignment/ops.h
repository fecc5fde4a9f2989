#pragma once
// Ops: the dispatcher every algorithm calls local operations through.
//
//   Ops ops(mesh);                       // the default track, no journal, unchecked
//   ops.phase("split long edges");
//   if (auto v = ops.split(e, "len 1.41 > 1.33")) ...
//
// For each operation it (1) calls the configured track's function (the student's own by
// default, or the reference's, so an algorithm can be graded independently of the
// student's local operations), (2) closes a journal step when a journal is attached,
// (3) in checked mode validates the touched neighbourhood and stops at the first operation
// that broke an invariant, (4) honours a cancellation flag and (5) an operation budget.

#include <atomic>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/track.h"
#include "journal/journal.h"
#include "mesh/mesh.h"

namespace dgp {

struct OpsOptions {
  const Track* track = nullptr;  // nullptr: default_track()
  Journal* journal = nullptr;    // records one step per operation, phase and iteration
  bool checked = false;          // validate_local after every operation
  const std::atomic<bool>* cancel = nullptr;  // set from another thread to stop
  std::size_t budget = std::numeric_limits<std::size_t>::max();  // operations allowed
};

// Why an algorithm was stopped by its Ops. Thrown out of the operation that stopped it.
class OpsStopped : public Error {
 public:
  enum class Reason { InvariantBroken, Cancelled, BudgetExhausted };
  OpsStopped(Reason reason, const std::string& message, std::vector<ElementRef> culprits = {})
      : Error(message), reason_(reason), culprits_(std::move(culprits)) {}
  Reason reason() const { return reason_; }
  // The elements named by the broken invariants (for highlighting).
  const std::vector<ElementRef>& culprits() const { return culprits_; }

 private:
  Reason reason_;
  std::vector<ElementRef> culprits_;
};

class Ops {
 public:
  explicit Ops(Mesh& mesh, OpsOptions options = {});
  ~Ops();
  Ops(const Ops&) = delete;
  Ops& operator=(const Ops&) = delete;

  // The track's operation on this mesh; `why` is appended to the step label
  // ("split e312 (len 1.41 > 1.33)"). \throw OpsStopped (checked mode, cancel, budget),
  // or whatever the track's function throws (NotImplemented for a stub).
  std::optional<Edge> flip(Edge e, std::string_view why = {});
  std::optional<Vertex> split(Edge e, std::string_view why = {});
  std::optional<Vertex> collapse(Edge e, std::string_view why = {});
  std::optional<Face> triangulate(Face f, std::string_view why = {});
  std::optional<Vertex> collapse_face(Face f, std::string_view why = {});
  std::optional<Face> dissolve(Edge e, std::string_view why = {});
  std::optional<Face> extrude(Face f, std::string_view why = {});
  // Any local operation of the list by its name ("split_edge"; functions.h) on the element
  // `target`; returns the element it returned, nullopt for a refusal. \throw InvalidInput
  // for a name that is not a local operation or a target of the wrong kind, else as above.
  std::optional<ElementRef> apply(std::string_view function, ElementRef target,
                                  std::string_view why = {});

  // Moves v to p, a direct write: the moves since the last step are closed into one step
  // by the next step(), phase(), iteration() or operation. \throw OpsStopped (cancel).
  void move(Vertex v, const glm::dvec3& p);

  // Closes the changes an algorithm made directly (e.g. moving vertices) as one step.
  void step(std::string label, std::vector<ElementRef> focus = {});
  // Markers the timeline can jump between. They commit pending changes first.
  void phase(std::string label);
  void iteration(int i);

  Mesh& mesh() { return mesh_; }
  const Track& track() const { return *track_; }
  std::size_t operations() const { return operations_; }  // attempted, refusals included
  std::size_t refusals() const { return refusals_; }

 private:
  class Recorder;  // observer that collects touched records and forwards to the journal
  template <class Result, class Element, class Function>
  std::optional<Result> run(const char* name, Element element, std::string_view why,
                            Function function);
  template <auto member, class Element>
  auto call(Element element, std::string_view why);  // run() on the track's `member`
  template <auto member>
  void apply_if_named(std::string_view function, ElementRef target, std::string_view why,
                      std::optional<ElementRef>& result);
  void before_operation(const char* name, const std::string& target);
  void after_operation(const std::string& call, const std::string& label,
                       std::vector<ElementRef> focus);
  void fail(const std::string& label, const std::string& message);

  Mesh& mesh_;
  OpsOptions options_;
  const Track* track_;
  std::unique_ptr<Recorder> recorder_;
  std::size_t operations_ = 0;
  std::size_t refusals_ = 0;
};

}  // namespace dgp
