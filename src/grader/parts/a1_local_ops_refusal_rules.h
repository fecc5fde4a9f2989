#pragma once
// The refusal rules of the local operations, as src/assignment/local_ops.h numbers them,
// in one table, so that feedback can name the rule a refusal was expected by:
// "expected a refusal (rule 3: the link condition)". Which rule refuses is decided by a
// classifier that is part of the hidden grading code (reference/grading/refusal_rules.cpp);
// a build without it names no rule.

#include <string>
#include <vector>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/protocol.h"

namespace dgp::grader {

struct RefusalRule {
  LocalOp op;
  int number;        // as in local_ops.h: flip (1)-(4), collapse (1)-(7), ...
  const char* text;  // "the link condition"
};

// Every numbered rule, by operation then number (a constant table) [O(1)].
const std::vector<RefusalRule>& refusal_rules();

// "rule 3: the link condition"; "" for a number the table does not hold [O(rules)].
std::string rule_text(LocalOp op, int number);

// The rule by which the contract refuses `op` on `mesh`, addressed at halfedge h (the
// runner's address_operation); 0 when it refuses by none, or when this build has no
// classifier [O(degrees)].
int refusal_rule(const Mesh& mesh, LocalOp op, Index h);

// True when this build has the classifier (the instructor's tree and the autograder).
bool has_refusal_classifier();

// "expected a refusal (rule 3: the link condition)" for operation k of the test, which the
// reference refused; "expected a refusal" when the rule cannot be told (no classifier, or
// no reference to rebuild the mesh before operation k) [O(k * V) for k > 0].
std::string expected_refusal(const TestCase& test, const Mesh& input, const Expected& expected,
                             std::size_t k);

}  // namespace dgp::grader
