// Part A1's judge: the expected results (computed with the reference, or stored in
// tests/expected), the task of their operations, and judge_local_ops() on what came back;
// a cost test is then timed against the reference (timing.h, a1_local_ops_cost.cpp).
// `dgp replay` is a1_local_ops_replay.cpp.

#include "grader/parts/a1_local_ops.h"

#include <exception>

#include "grader/expected.h"
#include "grader/part.h"
#include "grader/parts/a1_local_ops_generators.h"
#include "grader/parts/a1_local_ops_judge.h"
#include "grader/parts/a1_local_ops_replay.h"
#include "grader/parts/parts.h"
#include "grader/raw_dump.h"
#include "mesh/errors.h"
#include "mesh/geometry.h"

namespace dgp::grader {
namespace {

class LocalOpsGrader final : public PartGrader {
 public:
  std::string_view name() const override { return kLocalOpsPart; }

  Verdict grade(const TestCase& test, const Mesh& input,
                const PartContext& context) const override {
    const LocalOpsSpec& spec = local_ops_spec(test);
    const Expected expected = expected_for(test, input, context);
    Task task = make_task(test, input, expected.operations, context.track);
    task.checked = spec.cost_factor <= 0;  // a cost test times the operations alone
    ResultBundle bundle;
    double cpu_seconds = 0;
    if (auto failed = send_task(task, context, expected.operations.size(), bundle, &cpu_seconds))
      return *failed;
    LocalOpsResult yours;
    Mesh your_mesh;
    try {
      yours = local_ops_result(bundle.result, expected.operations.size() + 1);
      your_mesh = raw_dump_from_bytes(bundle.raw_dump, "the runner's raw dump");
    } catch (const IOError& error) {
      return garbled_result(error);
    }
    const Verdict verdict = judge_local_ops(test, input, expected, yours, your_mesh);
    if (!verdict.passed || spec.cost_factor <= 0) return verdict;
    return judge_cost(test, task, context.folder, cpu_seconds, context.runner,
                      result_bundle_limit(input, expected.operations.size()));
  }

  // Draws the operations (fixed, or a random sequence run on the reference) and runs the
  // reference on them.
  Expected expected(const TestCase& test, const Mesh& input) const override {
    if (!reference_available())
      throw Error("compute_expected: " + test.id +
                  ": the reference is not linked into this program");
    Expected expected;
    const LocalOpsSpec& spec = local_ops_spec(test);
    expected.operations = spec.random.count > 0
                              ? random_operations(input, spec.random, test.seed, reference_track())
                              : spec.make_operations(input, test.seed);
    Task task = make_task(test, input, expected.operations, "reference");
    task.local_ops_track = "";  // the expectation is the reference's own, whatever the test says
    expected.mesh = input;
    const LocalOpsResult result = execute_local_ops(task, expected.mesh);
    for (const Outcome& outcome : result.outcomes) {
      if (outcome.status != OutcomeStatus::Returned && outcome.status != OutcomeStatus::Refused)
        throw Error("compute_expected: " + test.id + ": the reference failed: " + outcome.message);
    }
    expected.outcomes = result.outcomes;
    return expected;
  }

  ReplayVerdict replay(const TestCase& test, const Mesh& input,
                       const ReplayContext& context) const override {
    return replay_local_ops(test, input, context);
  }
};

}  // namespace

double locate_tolerance(const Mesh& input) {
  return 1e-7 * std::max(bounding_box(input).diagonal(), 1e-300);
}

Task make_task(const TestCase& test, const Mesh& input, std::vector<OperationSpec> operations,
               const std::string& track) {
  Task task = make_task(test, track);
  set_local_ops_task(task, {locate_tolerance(input), std::move(operations)});
  return task;
}

LocalOpsSpec& local_ops_spec(TestCase& test) {
  if (LocalOpsSpec* spec = std::any_cast<LocalOpsSpec>(&test.spec)) return *spec;
  throw InvalidInput("local_ops_spec: " + test.id + " is not a test of part A1 (local operations)");
}

const LocalOpsSpec& local_ops_spec(const TestCase& test) {
  if (const LocalOpsSpec* spec = std::any_cast<LocalOpsSpec>(&test.spec)) return *spec;
  throw InvalidInput("local_ops_spec: " + test.id + " is not a test of part A1 (local operations)");
}

bool is_local_ops_test(const TestCase& test) { return std::any_cast<LocalOpsSpec>(&test.spec); }

TestCase local_ops_test(LocalOpsSpec spec) {
  TestCase test;
  test.part = kLocalOpsPart;
  test.spec = std::move(spec);
  return test;
}

const PartGrader& a1_local_ops_grader() {
  static const LocalOpsGrader grader;
  return grader;
}

}  // namespace dgp::grader
