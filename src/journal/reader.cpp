// Journal::Reader: a mesh copy of its own, moved along the journal's committed steps from
// another thread than the writer's.
#include <algorithm>
#include <iterator>
#include <string>

#include "journal/delta.h"
#include "journal/journal.h"
#include "mesh/errors.h"

namespace dgp {

// The copy gets room to double before its arrays move: the first seek past a split would
// otherwise copy the whole mesh inside one step (a 15 ms stall on 100k faces).
Journal::Reader::Reader(const Journal& journal) : journal_(&journal), mesh_(journal.initial_) {
  mesh_.reserve(2 * mesh_.vertex_slots(), 2 * mesh_.edge_slots(), 2 * mesh_.face_slots());
}

// Copies the pointers of the steps appended since the last call. The journal only drops a
// suffix and appends new steps, and path_ keeps its steps alive (so their addresses cannot
// be reused): a step found at its place proves the whole prefix before it unchanged.
void Journal::Reader::catch_up() {
  std::vector<StepPtr> dropped;  // path_'s steps the journal no longer has
  std::size_t shared = 0;
  {
    std::lock_guard lock(journal_->mutex_);
    const std::vector<StepPtr>& steps = journal_->steps_;
    shared = std::min(path_.size(), steps.size());
    while (shared > 0 && path_[shared - 1] != steps[shared - 1]) --shared;
    const auto first = path_.begin() + std::ptrdiff_t(shared);
    dropped.assign(std::make_move_iterator(first), std::make_move_iterator(path_.end()));
    path_.erase(first, path_.end());
    path_.insert(path_.end(), steps.begin() + std::ptrdiff_t(shared), steps.end());
  }
  // Walk back over the dropped steps this mesh went through, with our own copies of them.
  for (; cursor_ > shared; --cursor_)
    detail::apply_delta(mesh_, dropped[cursor_ - 1 - shared]->delta, false, &touched_);
}

void Journal::Reader::move_to(std::size_t target) {
  for (; cursor_ < target; ++cursor_)
    detail::apply_delta(mesh_, path_[cursor_]->delta, true, &touched_);
  for (; cursor_ > target; --cursor_)
    detail::apply_delta(mesh_, path_[cursor_ - 1]->delta, false, &touched_);
  touched_.drop_beyond(mesh_);
}

void Journal::Reader::seek(std::size_t step) {
  touched_.clear();
  catch_up();
  move_to(std::min(step, path_.size()));
}

bool Journal::Reader::next(StepKind kind) {
  touched_.clear();
  catch_up();
  const auto k = detail::find_step(path_, cursor_, kind, true);
  move_to(k.value_or(cursor_));
  return k.has_value();
}

bool Journal::Reader::previous(StepKind kind) {
  touched_.clear();
  catch_up();
  const auto k = detail::find_step(path_, cursor_, kind, false);
  move_to(k.value_or(cursor_));
  return k.has_value();
}

const Step* Journal::Reader::current() const {
  return cursor_ == 0 ? nullptr : path_[cursor_ - 1].get();
}

const Step& Journal::Reader::step(std::size_t k) const {
  if (k == 0 || k > path_.size())
    throw InvalidInput("Journal::Reader::step: step " + std::to_string(k) +
                       " is not known to this reader (steps 1.." + std::to_string(path_.size()) +
                       "; seek to catch up)");
  return *path_[k - 1];
}

}  // namespace dgp
