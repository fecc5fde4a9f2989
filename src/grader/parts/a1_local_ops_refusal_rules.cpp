#include "grader/parts/a1_local_ops_refusal_rules.h"

#include "grader/parts/a1_local_ops_run_operation.h"
#include "grader/runner.h"

namespace dgp::grader {

const std::vector<RefusalRule>& refusal_rules() {
  static const std::vector<RefusalRule> rules = {
      {local_op("flip_edge"), 1, "a boundary edge"},
      {local_op("flip_edge"), 2, "the two far corners are one vertex"},
      {local_op("flip_edge"), 3, "the far corners are already joined by an edge"},
      {local_op("flip_edge"), 4, "a new face would visit a vertex twice"},
      {local_op("split_edge"), 1,
       "two triangles next to the edge with the same third corner (a pillow)"},
      {local_op("collapse_edge"), 1, "a lone triangle next to the edge"},
      {local_op("collapse_edge"), 2, "two triangles next to the edge with the same third corner"},
      {local_op("collapse_edge"), 3, "the link condition"},
      {local_op("collapse_edge"), 4, "both endpoints on the boundary, the edge interior"},
      {local_op("collapse_edge"), 5,
       "the collapse would leave a pillow (two faces glued along all their edges)"},
      {local_op("collapse_edge"), 6,
       "the faces across a vanishing triangle's other edges are one face"},
      {local_op("collapse_edge"), 7, "a face not next to the edge holds both endpoints"},
      {local_op("triangulate_face"), 1, "a fan edge already exists"},
      {local_op("dissolve_edge"), 1, "a boundary edge"},
      {local_op("dissolve_edge"), 2, "the two faces share a vertex besides the endpoints"},
  };
  return rules;
}

std::string rule_text(LocalOp op, int number) {
  for (const RefusalRule& rule : refusal_rules())
    if (rule.op == op && rule.number == number)
      return "rule " + std::to_string(number) + ": " + rule.text;
  return "";
}

#ifdef DGP_HAVE_REFUSAL_CLASSIFIER
bool has_refusal_classifier() { return true; }
#else
bool has_refusal_classifier() { return false; }
int refusal_rule(const Mesh&, LocalOp, Index) { return 0; }
#endif

std::string expected_refusal(const TestCase& test, const Mesh& input, const Expected& expected,
                             std::size_t k) {
  const std::string plain = "expected a refusal";
  if (!has_refusal_classifier() || k >= expected.operations.size()) return plain;
  if (k > 0 && !reference_available()) return plain;
  Mesh before = input;
  if (k > 0) {  // the reference's mesh just before operation k
    Task task =
        make_task(test, input, {expected.operations.begin(), expected.operations.begin() + long(k)},
                  "reference");
    task.local_ops_track = "";
    execute_local_ops(task, before);
  }
  std::string why;
  const OperationSpec& op = expected.operations[k];
  const auto h = address_operation(before, op, locate_tolerance(input), why);
  if (!h) return plain;
  const std::string text = rule_text(op.op, refusal_rule(before, op.op, *h));
  return text.empty() ? plain : plain + " (" + text + ")";
}

}  // namespace dgp::grader
