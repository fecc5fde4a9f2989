#include "viewer/core/replay.h"

#include <deque>
#include <mutex>
#include <stdexcept>

#include "grader/parts/a1_local_ops_run_operation.h"

namespace dgp::viewer {

namespace {

// Operation k as the runner runs it, through Ops, so that in checked mode a broken
// invariant ends the run as Ops reports it (its elements in red).
void run_one(Ops& ops, const grader::LocalOpsTask& task, std::size_t k) {
  const grader::OperationSpec& op = task.operations[k];
  std::string why;
  const auto h = grader::address_operation(ops.mesh(), op, task.locate_tolerance, why);
  if (!h)
    throw std::runtime_error("op #" + std::to_string(k + 1) + ": cannot " + grader::describe(op) +
                             ": " + why);
  grader::apply_operation(ops, op, *h);
}

}  // namespace

const Algorithm& replay_algorithm(const grader::Task& task) {
  static std::mutex mutex;
  static std::deque<Algorithm> made;  // a deque keeps its elements where they are
  Algorithm algorithm;
  algorithm.name = "replay " + task.test;
  algorithm.description = "the operations of graded test " + task.test;
  algorithm.test_only = true;
  algorithm.run = [payload = grader::local_ops_task(task)](const Track&, Ops& ops,
                                                           std::span<const std::string>) {
    for (std::size_t k = 0; k < payload.operations.size(); ++k) {
      ops.iteration(int(k + 1));
      run_one(ops, payload, k);
    }
  };
  std::lock_guard lock(mutex);
  return made.emplace_back(std::move(algorithm));
}

bool stop_before_operation(Session& session, const grader::Task& replayed, std::size_t number) {
  const grader::LocalOpsTask task = grader::local_ops_task(replayed);
  if (number == 0 || number > task.operations.size()) {
    session.seek(session.steps());
    return false;
  }
  const std::string marker = "iteration " + std::to_string(number);
  session.seek(session.steps());  // a reader knows the steps up to its last seek
  for (std::size_t k = 1; k <= session.steps(); ++k) {  // steps count from 1
    const Step& step = session.step_at(k);
    if (step.kind != StepKind::Iteration || step.label != marker) continue;
    session.seek(k);  // the marker's after-state: the mesh just before the operation
    const grader::OperationSpec& op = task.operations[number - 1];
    std::string why;
    const auto h =
        grader::locate_halfedge(session.mesh(), op.from, op.to, task.locate_tolerance, why);
    if (!h) {
      session.say(MessageLevel::Error, "operation #" + std::to_string(number) + ": " + why);
      return true;
    }
    const bool on_face = grader::takes_face(op.op);
    const Halfedge halfedge = session.mesh().halfedge(*h);
    session.select(on_face ? ElementRef{ElementKind::Face, halfedge.face().index()}
                           : ElementRef{ElementKind::Edge, halfedge.edge().index()});
    std::string text =
        "stopped before operation #" + std::to_string(number) + " (" + grader::describe(op) + ")";
    if (session.run() && !session.run()->running() && !session.run()->outcome().message.empty())
      text += "; the run ended: " + session.run()->outcome().message;
    session.say(MessageLevel::Info, text);
    return true;
  }
  return false;
}

}  // namespace dgp::viewer
