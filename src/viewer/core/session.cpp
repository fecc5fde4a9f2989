#include "viewer/core/session.h"

#include <algorithm>

#include "assignment/ops.h"
#include "mesh/errors.h"
#include "mesh/validate.h"

namespace dgp::viewer {

namespace {
constexpr const char* kOpNames[] = {"flip",          "split",    "collapse", "triangulate",
                                    "collapse_face", "dissolve", "extrude"};
constexpr std::size_t kMaxPendingTouched = 1 << 20;  // beyond this a full rebuild is cheaper
}  // namespace

const char* local_op_name(LocalOp op) { return kOpNames[int(op)]; }

LocalOp parse_local_op(std::string_view name) {
  for (int i = 0; i < 7; ++i) {
    if (name == kOpNames[i]) return LocalOp(i);
  }
  throw InvalidInput("unknown operation '" + std::string(name) +
                     "' (flip, split, collapse, triangulate, collapse_face, dissolve, extrude)");
}

bool takes_face(LocalOp op) {
  return op == LocalOp::Triangulate || op == LocalOp::CollapseFace || op == LocalOp::Extrude;
}

struct Session::Edit {
  explicit Edit(Mesh m) : mesh(std::move(m)), journal(mesh) {}
  Mesh mesh;
  Journal journal;
};

Session::Session(Mesh mesh) : edit_(std::make_unique<Edit>(std::move(mesh))) {
  attach(edit_->journal);
}

Session::~Session() {
  reader_.reset();  // the reader refers to the journal of edit_ or run_
}

void Session::attach(const Journal& journal) {
  reader_ = std::make_unique<Journal::Reader>(journal);
  changes_ = Changes{true, {}};
}

void Session::note_touched() {
  if (changes_.rebuild) return;
  const auto& touched = reader_->touched();
  changes_.touched.insert(changes_.touched.end(), touched.begin(), touched.end());
  if (changes_.touched.size() > kMaxPendingTouched) changes_ = Changes{true, {}};
}

Changes Session::take_changes() { return std::exchange(changes_, Changes{}); }

void Session::say(MessageLevel level, std::string text) { message_ = {level, std::move(text)}; }

void Session::seek(std::size_t step) {
  reader_->seek(step);
  note_touched();
}

void Session::step(long delta) {
  const long target = long(cursor()) + delta;
  seek(std::size_t(std::clamp<long>(target, 0, long(steps()))));
}

bool Session::next(StepKind kind) {
  const bool moved = reader_->next(kind);
  note_touched();
  return moved;
}

bool Session::previous(StepKind kind) {
  const bool moved = reader_->previous(kind);
  note_touched();
  return moved;
}

std::string Session::step_label() const {
  const std::string where = std::to_string(cursor()) + "/" + std::to_string(steps()) + " ";
  const Step* s = current();
  if (!s) return where + "initial mesh";
  std::string label = where + s->label;
  if (s->status == StepStatus::Invalid) label += " [invalid: " + s->message + "]";
  return label;
}

void Session::select(Selection s) {
  selection = s;
  if (s) say(MessageLevel::Info, "selected " + element_name(s->kind, s->index));
}

bool Session::walk_selection(Walk w) {
  if (!selection) {
    say(MessageLevel::Warning, "nothing selected");
    return false;
  }
  std::string why;
  const Selection to = walk(mesh(), *selection, w, &why);
  if (!to) {
    say(MessageLevel::Warning, std::string(walk_name(w)) + ": " + why);
    return false;
  }
  select(to);
  return true;
}

std::vector<ElementRef> Session::focus() const {
  const Step* s = current();
  return s ? s->focus : std::vector<ElementRef>{};
}

std::vector<ElementRef> Session::culprits() const {
  if (run_) {
    const RunOutcome outcome = run_->outcome();
    if (outcome.status == RunStatus::InvariantBroken && cursor() == steps())
      return outcome.culprits;
    return {};
  }
  return cursor() == edit_culprit_step_ ? edit_culprits_ : std::vector<ElementRef>{};
}

void Session::start_run(RunRequest request) {
  if (running()) throw InvalidInput("a run is in progress: cancel it first");
  const Mesh input = mesh();  // the step shown is the run's input
  reader_.reset();
  run_ = std::make_unique<Run>(input, std::move(request));
  attach(run_->journal());
  edit_.reset();
  edit_culprits_.clear();
  run_reported_ = false;
  say(MessageLevel::Info, "running " + run_->request().algorithm->name + " on the " +
                              std::string(run_->request().track->name) + " track");
}

void Session::cancel_run() {
  if (!running()) return;
  run_->cancel();
  say(MessageLevel::Info, "cancelling: the run stops at its next operation");
}

bool Session::poll_run() {
  if (run_ && reader_->size() < reader_->available())
    reader_->seek(cursor());  // learn new steps, stay put
  if (!run_ || run_reported_ || run_->running()) return false;
  run_reported_ = true;
  const RunOutcome outcome = run_->outcome();
  std::string text = run_->request().algorithm->name + " " + run_status_name(outcome.status) +
                     " after " + std::to_string(outcome.operations) + " operations, " +
                     std::to_string(run_->journal().size()) + " steps";
  if (!outcome.message.empty()) text += ": " + outcome.message;
  say(outcome.status == RunStatus::Finished ? MessageLevel::Info : MessageLevel::Error, text);
  return true;
}

void Session::end_run_to_edit() {
  const Mesh shown = mesh();
  reader_.reset();
  run_.reset();
  edit_ = std::make_unique<Edit>(shown);
  attach(edit_->journal);
}

namespace {

ElementRef ref(Vertex v) { return {ElementKind::Vertex, v.index()}; }
ElementRef ref(Edge e) { return {ElementKind::Edge, e.index()}; }
ElementRef ref(Face f) { return {ElementKind::Face, f.index()}; }

template <class Result>
std::optional<ElementRef> as_ref(const std::optional<Result>& r) {
  return r ? std::optional<ElementRef>(ref(*r)) : std::nullopt;
}

// The track's function on the edit mesh. Flip, split, collapse and triangulate go through
// Ops in checked mode (local validation, an invalid step on failure); the extra-credit ones
// are not in Ops, so they are validated here over the whole mesh.
std::optional<ElementRef> run_local_op(LocalOp op, const Track& track, Mesh& m, Journal& journal,
                                       Index i, const std::string& call) {
  if (int(op) <= int(LocalOp::Triangulate)) {
    Ops ops(m, OpsOptions{&track, &journal, true});
    switch (op) {
      case LocalOp::Flip: return as_ref(ops.flip(m.edge(i)));
      case LocalOp::Split: return as_ref(ops.split(m.edge(i)));
      case LocalOp::Collapse: return as_ref(ops.collapse(m.edge(i)));
      default: return as_ref(ops.triangulate(m.face(i)));
    }
  }
  std::optional<ElementRef> result;
  if (op == LocalOp::CollapseFace) result = as_ref(track.collapse_face(m, m.face(i)));
  if (op == LocalOp::Dissolve) result = as_ref(track.dissolve_edge(m, m.edge(i)));
  if (op == LocalOp::Extrude) result = as_ref(track.extrude_face(m, m.face(i)));
  if (!result) {
    if (journal.has_pending_changes()) {
      throw OpsStopped(OpsStopped::Reason::InvariantBroken, call + " refused but changed the mesh");
    }
    return result;
  }
  if (const ValidationReport report = validate(m); !report.ok()) {
    std::vector<ElementRef> culprits;
    for (const Violation& v : report.violations) culprits.push_back({v.kind, v.index});
    throw OpsStopped(OpsStopped::Reason::InvariantBroken,
                     call + " broke " + report.violations.front().to_string(), culprits);
  }
  const ElementKind kind = takes_face(op) ? ElementKind::Face : ElementKind::Edge;
  journal.commit(call, StepKind::Operation, {{kind, i}, *result}, StepStatus::Valid);
  return result;
}

// The element an operation runs on, from the selection; nullopt with `why` set.
std::optional<Index> op_target(const Mesh& mesh, LocalOp op, const ElementRef& s,
                               std::string& why) {
  if (!exists(mesh, s)) {
    why = element_name(s.kind, s.index) + " no longer exists";
    return std::nullopt;
  }
  if (takes_face(op)) {
    if (s.kind == ElementKind::Face) return s.index;
    if (s.kind == ElementKind::Halfedge && mesh.halfedge_record(s.index).face != kNoIndex) {
      return mesh.halfedge_record(s.index).face;
    }
    why = std::string(local_op_name(op)) + " needs a face (or a halfedge inside one)";
    return std::nullopt;
  }
  if (s.kind == ElementKind::Edge) return s.index;
  if (s.kind == ElementKind::Halfedge) return s.index / 2;
  why = std::string(local_op_name(op)) + " needs an edge or a halfedge";
  return std::nullopt;
}

}  // namespace

bool Session::apply(LocalOp op, const Track& track) {
  if (running()) return say(MessageLevel::Error, "a run is in progress: cancel it first"), false;
  if (!selection) return say(MessageLevel::Warning, "select an edge or a face first"), false;
  std::string why;
  const std::optional<Index> target = op_target(mesh(), op, *selection, why);
  if (!target) return say(MessageLevel::Warning, why), false;
  if (run_) end_run_to_edit();
  Journal& journal = edit_->journal;
  journal.seek(cursor());  // the writer's mesh must be the one shown
  const std::size_t before = journal.cursor();
  const std::string call =
      std::string(local_op_name(op)) + " " +
      element_name(takes_face(op) ? ElementKind::Face : ElementKind::Edge, *target);
  std::optional<ElementRef> result;
  std::string failure;
  std::vector<ElementRef> culprits;
  try {
    result = run_local_op(op, track, edit_->mesh, journal, *target, call);
  } catch (const OpsStopped& stopped) {
    failure = stopped.what();
    culprits = stopped.culprits();
  } catch (const std::exception& error) {
    failure = call + " on the " + std::string(track.name) + " track threw: " + error.what();
  }
  if (!failure.empty()) {
    if (journal.has_pending_changes()) {
      journal.commit(call, StepKind::Operation, {}, StepStatus::Invalid, failure);
    }
    const bool broke = journal.cursor() > before;
    if (broke) journal.seek(before);
    reader_->seek(journal.cursor());
    note_touched();
    edit_culprits_ = culprits;
    edit_culprit_step_ = journal.cursor();
    say(MessageLevel::Error, failure + (broke ? "; undone (redo shows the broken result)" : ""));
    return false;
  }
  reader_->seek(journal.cursor());
  note_touched();
  edit_culprits_.clear();
  if (!result) return say(MessageLevel::Warning, call + ": refused (the mesh is unchanged)"), false;
  selection = result;
  say(MessageLevel::Info, call + ": returned " + element_name(result->kind, result->index));
  return true;
}

bool Session::undo() {
  if (cursor() == 0) return say(MessageLevel::Warning, "nothing to undo"), false;
  if (run_) {
    step(-1);
  } else {
    edit_->journal.seek(cursor() - 1);
    reader_->seek(edit_->journal.cursor());
    note_touched();
  }
  say(MessageLevel::Info, "undo: " + step_label());
  return true;
}

bool Session::redo() {
  if (cursor() >= steps()) return say(MessageLevel::Warning, "nothing to redo"), false;
  if (run_) {
    step(1);
  } else {
    edit_->journal.seek(cursor() + 1);
    reader_->seek(edit_->journal.cursor());
    note_touched();
  }
  say(MessageLevel::Info, "redo: " + step_label());
  return true;
}

}  // namespace dgp::viewer

namespace dgp::viewer {
std::optional<std::size_t> first_divergence(const Session& a, const Session& b,
                                            std::size_t& checked) {
  const std::size_t known = std::min(a.known_steps(), b.known_steps());
  for (; checked < known; ++checked) {
    const Step& x = a.step_at(checked + 1);
    const Step& y = b.step_at(checked + 1);
    if (x.label != y.label || x.focus != y.focus) return checked + 1;
  }
  // A run that ended short of the other's steps diverges right after its last step.
  const bool a_short = !a.running() && a.steps() == known && b.known_steps() > known;
  const bool b_short = !b.running() && b.steps() == known && a.known_steps() > known;
  if (a_short || b_short) return known + 1;
  return std::nullopt;
}
}  // namespace dgp::viewer
