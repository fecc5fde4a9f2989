// Part A6's judge: the test's queries, answered by the runner and judged against the
// framework's own queries (judge_queries); a speed-up test is timed instead (timing.h).

#include "grader/parts/a6_queries.h"

#include <exception>
#include <iostream>

#include "grader/expected.h"
#include "grader/part.h"
#include "grader/parts/a6_queries_judge.h"
#include "grader/parts/parts.h"
#include "grader/runner.h"
#include "mesh/errors.h"
#include "mesh/text.h"

namespace dgp::grader {
namespace {

class QueriesGrader final : public PartGrader {
 public:
  std::string_view name() const override { return kQueriesPart; }

  Verdict grade(const TestCase& test, const Mesh& input,
                const PartContext& context) const override {
    const QuerySpec& spec = query_spec(test);
    if (spec.min_speedup > 0)
      return run_and_judge_speedup(test, context.runner, context.track, context.folder, input);
    const QueriesTask payload{spec.make_queries(input, test.seed)};
    Task task = make_task(test, context.track);
    set_queries_task(task, payload);
    ResultBundle bundle;
    if (auto failed = send_task(task, context, payload.queries.size(), bundle)) return *failed;
    QueriesResult yours;
    try {
      yours = queries_result(bundle.result, payload.queries.size() + 1);
    } catch (const IOError& error) {
      return garbled_result(error);
    }
    return judge_queries(test, input, payload.queries, yours);
  }

  // The test's queries answered by the track in this process, judged like the grader.
  ReplayVerdict replay(const TestCase& test, const Mesh& input,
                       const ReplayContext& context) const override {
    const QueriesTask payload{query_spec(test).make_queries(input, test.seed)};
    Task task = make_task(test, context.track);
    set_queries_task(task, payload);
    write_task(task, context.dir / "task.json");
    Mesh mesh = input;
    const QueriesResult result = queries_result(execute_task(task, mesh), payload.queries.size());
    print_replay_heading(test, context.input_path);
    std::cout << "answered " << result.answers.size() << " of " << payload.queries.size()
              << " queries\n";
    return {print_replay_verdict(judge_queries(test, input, payload.queries, result)),
            context.input_path};
  }
};

}  // namespace

QuerySpec& query_spec(TestCase& test) {
  if (QuerySpec* spec = std::any_cast<QuerySpec>(&test.spec)) return *spec;
  throw InvalidInput("query_spec: " + test.id + " is not a test of part A6 (queries)");
}

const QuerySpec& query_spec(const TestCase& test) {
  if (const QuerySpec* spec = std::any_cast<QuerySpec>(&test.spec)) return *spec;
  throw InvalidInput("query_spec: " + test.id + " is not a test of part A6 (queries)");
}

bool is_query_test(const TestCase& test) { return std::any_cast<QuerySpec>(&test.spec); }

const PartGrader& a6_queries_grader() {
  static const QueriesGrader grader;
  return grader;
}

}  // namespace dgp::grader
