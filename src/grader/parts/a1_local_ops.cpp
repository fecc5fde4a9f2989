// Part A1's judge: the expected results (computed with the reference, or stored in
// tests/expected), the task of their operations, and judge_local_ops() on what came back;
// a cost test is then timed against the reference (timing.h).

#include "grader/parts/a1_local_ops.h"

#include <exception>

#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/part.h"
#include "grader/parts/parts.h"
#include "grader/raw_dump.h"
#include "grader/timing.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

Verdict garbled(const IOError& error) {
  return {false, "garbled result",
          std::string("the runner's result cannot be read: ") + error.what()};
}

class LocalOpsGrader final : public PartGrader {
 public:
  std::string_view name() const override { return kLocalOpsPart; }

  Verdict grade(const TestCase& test, const Mesh& input,
                const PartContext& context) const override {
    const LocalOpsSpec& spec = local_ops_spec(test);
    const Expected expected = context.expected_from_files
                                  ? load_expected(test, input, context.expected_dir)
                                  : compute_expected(test, input);
    Task task = make_task(test, input, expected.operations, context.track);
    task.checked = spec.cost_factor <= 0;  // a cost test times the operations alone
    write_task(task, context.folder / "task.json");
    ResultBundle bundle;
    double cpu_seconds = 0;
    if (auto failed = context.receive(expected.operations.size(), bundle, &cpu_seconds))
      return *failed;
    LocalOpsResult yours;
    Mesh your_mesh;
    try {
      yours = local_ops_result(bundle.result, expected.operations.size() + 1);
      your_mesh = raw_dump_from_bytes(bundle.raw_dump, "the runner's raw dump");
    } catch (const IOError& error) {
      return garbled(error);
    }
    const Verdict verdict = judge_local_ops(test, input, expected, yours, your_mesh);
    if (!verdict.passed || spec.cost_factor <= 0) return verdict;
    return judge_cost(test, task, context.folder, cpu_seconds, context.runner,
                      result_bundle_limit(input, expected.operations.size()));
  }
};

}  // namespace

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
