#include "grader/parts/a1_local_ops_judge.h"

#include <sstream>

#include <glm/geometric.hpp>

#include "grader/parts/a1_local_ops_refusal_rules.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "grader/raw_dump.h"
#include "mesh/geometry.h"

namespace dgp::grader {
namespace {

std::string point(const glm::dvec3& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return out.str();
}

std::string points(const std::vector<glm::dvec3>& ps) {
  std::string text;
  for (const glm::dvec3& p : ps) text += (text.empty() ? "" : ", ") + point(p);
  return text.empty() ? "nothing (an erased or out-of-range element)" : text;
}

// Same points in any order, each within `tolerance` of a distinct partner.
bool same_points(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                 double tolerance) {
  if (a.size() != b.size()) return false;
  std::vector<bool> used(b.size(), false);
  for (const glm::dvec3& p : a) {
    bool found = false;
    for (std::size_t k = 0; k < b.size() && !found; ++k) {
      if (!used[k] && glm::length(p - b[k]) <= tolerance) used[k] = found = true;
    }
    if (!found) return false;
  }
  return true;
}

std::string what_returned(const Outcome& outcome) {
  if (outcome.status == OutcomeStatus::Refused) return "refused";
  const ReturnedElement& e = *outcome.element;
  return std::string("returned a ") + kind_name(e.kind) + " at " + points(e.positions);
}

Verdict fail(std::string reason, std::string details) {
  return {false, std::move(reason), std::move(details)};
}

// A failure of the runner's own outcome (threw, not implemented, stopped) at operation k.
Verdict failed_outcome(const Outcome& yours, std::size_t k, const OperationSpec& op, bool single) {
  const std::string where =
      single ? "" : "operation #" + std::to_string(k + 1) + " (" + describe(op) + "): ";
  switch (yours.status) {
    case OutcomeStatus::NotImplemented:  // any operation: the same message for every round
      return fail("not implemented", student_message(yours.message));
    case OutcomeStatus::Threw:
      return fail("threw an exception", where + student_message(yours.message));
    default: {
      const bool broke = yours.stop_reason == OpsStopped::Reason::InvariantBroken;
      return fail(broke ? "broke an invariant" : "stopped", where + student_message(yours.message));
    }
  }
}

// Operation k, which the reference refused, was not refused by yours: names the rule.
Verdict missed_refusal(const TestCase& test, const Mesh& input, const Expected& expected,
                       const Outcome& yours, std::size_t k, bool single) {
  const std::string where = (single ? "" : "operation #" + std::to_string(k + 1) + " ") + "(" +
                            describe(expected.operations[k]) + "): ";
  const std::string wanted = expected_refusal(test, input, expected, k);
  if (yours.status == OutcomeStatus::Returned)
    return fail("did not refuse", where + wanted + ", yours " + what_returned(yours));
  const bool threw = yours.status == OutcomeStatus::Threw;
  return fail(threw ? "threw an exception" : "did not refuse",
              where + wanted + ", yours did not: " + student_message(yours.message));
}

// Compares outcome k; an empty optional when it agrees with the reference's.
std::optional<Verdict> compare_outcome(const Outcome& yours, const Outcome& expected, std::size_t k,
                                       const OperationSpec& op, bool single, double tolerance) {
  if (yours.status != OutcomeStatus::Returned && yours.status != OutcomeStatus::Refused)
    return failed_outcome(yours, k, op, single);
  const std::string where =
      (single ? "" : "operation #" + std::to_string(k + 1) + " ") + "(" + describe(op) + ")";
  if (yours.status != expected.status) {
    const bool refused = yours.status == OutcomeStatus::Refused;
    return fail(
        refused ? "refused, reference did not" : "did not refuse",
        where + ": the reference " + what_returned(expected) + ", yours " + what_returned(yours));
  }
  if (yours.status == OutcomeStatus::Returned &&
      (yours.element->kind != expected.element->kind ||
       !same_points(yours.element->positions, expected.element->positions, tolerance))) {
    return fail("returned the wrong element", where + ": the reference " + what_returned(expected) +
                                                  ", yours " + what_returned(yours));
  }
  return std::nullopt;
}

bool all_refused(const std::vector<Outcome>& outcomes) {
  for (const Outcome& outcome : outcomes)
    if (outcome.status != OutcomeStatus::Refused) return false;
  return !outcomes.empty();
}

}  // namespace

Verdict judge_local_ops(const TestCase& test, const Mesh& input, const Expected& expected,
                        const LocalOpsResult& yours, const Mesh& your_mesh) {
  const FreezeGuard frozen_input(input), frozen_yours(your_mesh), frozen_expected(expected.mesh);
  const double tolerance =
      test.position_tolerance * std::max(bounding_box(input).diagonal(), 1e-300);
  const bool single = expected.operations.size() == 1;
  for (std::size_t k = 0; k < expected.outcomes.size(); ++k) {
    if (k >= yours.outcomes.size())
      return fail("incomplete result",
                  "the runner reported " + std::to_string(yours.outcomes.size()) + " of " +
                      std::to_string(expected.outcomes.size()) + " operations");
    const OutcomeStatus got = yours.outcomes[k].status;
    if (expected.outcomes[k].status == OutcomeStatus::Refused && got != OutcomeStatus::Refused &&
        got != OutcomeStatus::NotImplemented)
      return missed_refusal(test, input, expected, yours.outcomes[k], k, single);
    if (auto verdict = compare_outcome(yours.outcomes[k], expected.outcomes[k], k,
                                       expected.operations[k], single, 1e3 * tolerance + 1e-12))
      return *verdict;
  }
  if (all_refused(expected.outcomes)) {
    Mesh before = input;  // as the runner left it: each call preceded by its addressing
    for (const OperationSpec& op : expected.operations) {
      std::string why;
      address_operation(before, op, locate_tolerance(input), why);
    }
    if (const std::string difference = first_raw_difference(before, your_mesh); !difference.empty())
      return fail("refused but changed the mesh",
                  "a refusal must leave the mesh unchanged, bit for bit: " + difference);
  }
  if (local_ops_spec(test).random.count == 0 && expected.operations.size() > 1) {
    if (std::optional<Verdict> problem = whole_mesh_problem(your_mesh, expected.mesh))
      return *problem;
    return judge_components(test, your_mesh, expected.mesh, yours.outcomes, expected.outcomes,
                            expected.operations);
  }
  const Outcome* your_last = yours.outcomes.empty() ? nullptr : &yours.outcomes.back();
  const Outcome* expected_last = expected.outcomes.empty() ? nullptr : &expected.outcomes.back();
  return judge_mesh(test, your_mesh, expected.mesh, your_last, expected_last);
}

}  // namespace dgp::grader
