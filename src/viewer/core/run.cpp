#include "viewer/core/run.h"

#include <chrono>

#include "assignment/ops.h"
#include "mesh/errors.h"

namespace dgp::viewer {

const char* run_status_name(RunStatus status) {
  static const char* const names[] = {"running",   "finished",         "threw",
                                      "cancelled", "invariant broken", "budget exhausted"};
  return names[int(status)];
}

Run::Run(const Mesh& input, RunRequest request) : request_(std::move(request)) {
  if (!request_.algorithm || !request_.track)
    throw InvalidInput("Run: no algorithm or track given");
  state_ = std::make_shared<State>(input);
  // The thread gets its own copies: it may outlive this object (see ~Run).
  thread_ = std::thread([state = state_, request = request_] { work(state, request); });
}

Run::~Run() {
  cancel();
  if (wait(1.0))
    thread_.join();
  else
    thread_.detach();
}

void Run::work(const std::shared_ptr<State>& state, const RunRequest& request) {
  RunOutcome outcome;
  OpsOptions options{request.ops_track ? request.ops_track : request.track, &state->journal,
                     request.checked, &state->cancel, request.budget};
  Ops ops(state->mesh, options);
  try {
    request.algorithm->run(*request.track, ops, settings_of(request.parameters));
    outcome.status = RunStatus::Finished;
  } catch (const OpsStopped& stopped) {
    switch (stopped.reason()) {
      case OpsStopped::Reason::Cancelled: outcome.status = RunStatus::Cancelled; break;
      case OpsStopped::Reason::InvariantBroken: outcome.status = RunStatus::InvariantBroken; break;
      case OpsStopped::Reason::BudgetExhausted: outcome.status = RunStatus::BudgetExhausted; break;
      case OpsStopped::Reason::BadResult:
      case OpsStopped::Reason::OutsideOps: outcome.status = RunStatus::Threw; break;
    }
    outcome.message = stopped.what();
    outcome.culprits = stopped.culprits();
  } catch (const std::exception& error) {
    outcome.status = RunStatus::Threw;
    outcome.message = error.what();
  }
  // Changes the algorithm made after its last operation still become a step.
  if (state->journal.has_pending_changes())
    state->journal.commit("last changes", StepKind::Explicit);
  outcome.operations = ops.operations();
  std::lock_guard lock(state->mutex);
  state->outcome = std::move(outcome);
  state->ended.notify_all();
}

bool Run::running() const {
  std::lock_guard lock(state_->mutex);
  return state_->outcome.status == RunStatus::Running;
}

RunOutcome Run::outcome() const {
  std::lock_guard lock(state_->mutex);
  return state_->outcome;
}

bool Run::wait(double seconds) const {
  std::unique_lock lock(state_->mutex);
  return state_->ended.wait_for(lock, std::chrono::duration<double>(seconds),
                                [&] { return state_->outcome.status != RunStatus::Running; });
}

}  // namespace dgp::viewer
