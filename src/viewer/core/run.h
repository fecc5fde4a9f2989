#pragma once
// One algorithm run on a worker thread. The worker owns its mesh and the journal it
// records into through Ops; the window only reads the journal (Journal::Reader), so it
// never waits on student code. A run ends by finishing, throwing, being cancelled (checked
// before each operation) or, in checked mode, at the first operation that broke an
// invariant.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "assignment/track.h"
#include "journal/journal.h"
#include "viewer/core/algorithms.h"

namespace dgp::viewer {

enum class RunStatus { Running, Finished, Threw, Cancelled, InvariantBroken, BudgetExhausted };
const char* run_status_name(RunStatus status);  // "running", "finished", "threw", ...

struct RunOutcome {
  RunStatus status = RunStatus::Running;
  std::string message;               // what() of the exception that ended it
  std::vector<ElementRef> culprits;  // InvariantBroken: the elements the validator named
  std::size_t operations = 0;        // attempted, refusals included
};

struct RunRequest {
  const Algorithm* algorithm = nullptr;
  Parameters parameters;
  const Track* track = nullptr;  // whose algorithm runs
  bool checked = false;
  std::size_t budget = std::numeric_limits<std::size_t>::max();
  const Track* ops_track = nullptr;  // whose local operations it calls; nullptr: track
};

class Run {
 public:
  // Copies the input and starts the worker. \throw InvalidInput without an algorithm or track.
  Run(const Mesh& input, RunRequest request);
  // Cancels and waits for the worker up to a second; a worker stuck inside student code
  // is left running detached (it owns what it uses) rather than freezing the window.
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  const Journal& journal() const { return state_->journal; }
  const RunRequest& request() const { return request_; }
  void cancel() { state_->cancel = true; }
  bool running() const;
  RunOutcome outcome() const;
  // Waits until the run ends or `seconds` pass; true when it ended.
  bool wait(double seconds) const;

 private:
  struct State {
    explicit State(const Mesh& input) : mesh(input), journal(mesh) {}
    Mesh mesh;
    Journal journal;
    std::atomic<bool> cancel{false};
    mutable std::mutex mutex;
    mutable std::condition_variable ended;
    RunOutcome outcome;
  };
  static void work(const std::shared_ptr<State>& state, const RunRequest& request);

  RunRequest request_;
  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace dgp::viewer
