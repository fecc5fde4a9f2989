#pragma once
// Part A2, subdivision (handout A2): what its tests, tasks and results carry. A task names
// a scheme of the assignment table (functions.h) and its settings; the result reports how
// the scheme ended and the mesh it left (the framework's raw dump). The runner side is
// a2_subdivision_run.cpp (payloads a2_subdivision_protocol.cpp), the judge
// a2_subdivision.cpp, the tests a2_subdivision_catalog.cpp and
// reference/grading/a2_subdivision_hidden.cpp.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "grader/protocol.h"
#include "mesh/mesh.h"

namespace dgp::grader {

struct TestCase;
struct Expected;
struct Verdict;
enum class TestKind;

// What an A2 test holds beside the framework's TestCase fields.
struct SubdivisionSpec {
  const FunctionInfo* scheme = nullptr;  // linear_subdivide, catmull_clark_subdivide, ...
  std::vector<std::string> settings;     // "levels=2", "weights=loop", ...
};
inline constexpr std::string_view kSubdivisionPart = "a2_subdivision";
// The A2 part of `test`. \throw InvalidInput when the test belongs to another part.
const SubdivisionSpec& subdivision_spec(const TestCase& test);
bool is_subdivision_test(const TestCase& test);

// The task's payload: the scheme by name and its settings.
struct SubdivisionTask {
  std::string function;
  std::vector<std::string> settings;
  bool operator==(const SubdivisionTask&) const = default;
};
// The result's payload: how the scheme ended (Returned, Threw, NotImplemented, Stopped).
struct SubdivisionResult {
  OutcomeStatus status = OutcomeStatus::Returned;
  bool invalid_input = false;  // Threw: a dgp::InvalidInput
  std::optional<OpsStopped::Reason> stop_reason;
  std::string message;
  bool operator==(const SubdivisionResult&) const = default;
};

void set_subdivision_task(Task& task, const SubdivisionTask& payload);
// \throw InvalidInput naming the bad field.
SubdivisionTask subdivision_task(const Task& task);
void set_subdivision_result(RunResult& result, const SubdivisionResult& payload);
// Reads the untrusted payload, every field type-checked and the message truncated; a
// result the runner stopped before running reads as Stopped. \throw IOError naming `name`.
SubdivisionResult subdivision_result(const RunResult& result,
                                     const std::string& name = "the runner's result");

// The runner's side: the scheme of `graded` on `mesh` through an Ops on `local_ops`
// (checked when task.checked). Never throws for what the track's functions do.
SubdivisionResult run_subdivision(const Task& task, const SubdivisionTask& payload,
                                  const Track& graded, const Track& local_ops, Mesh& mesh);

// The reference's result for `test` on `input`, run in this process (expected.h).
// \throw Error when the reference is not linked or fails.
Expected subdivision_expected(const TestCase& test, const Mesh& input);
// The mesh the test's last level starts from: the input for one level, else the
// reference's result one level short; nullopt when the reference is not linked.
std::optional<Mesh> subdivision_previous_level(const TestCase& test, const Mesh& input);

// Judges your result: how the scheme ended, validity, connectivity isomorphic to
// `expected` (anchored at old vertex 0, which every scheme keeps), then positions within
// the test's tolerance of the diagonal; a differing position is told with its vertex, its
// old neighbours and the rule that applies. `previous` is the mesh the last level started
// from (for the rule), when known [O(V + H + F)].
Verdict judge_subdivision(const TestCase& test, const Mesh& expected, const Mesh* previous,
                          const SubdivisionResult& yours, const Mesh& your_mesh);

// Shorthands for catalog entries (a2_subdivision_catalog.cpp,
// reference/grading/a2_subdivision_hidden.cpp).
namespace entries {
// A test of `scheme` (linear_subdivide, ...) with `settings` ("levels=2") on `mesh`.
TestCase subdivision_test(std::string id, std::string title, TestKind kind, double points,
                          std::string_view scheme, std::vector<std::string> settings,
                          std::function<Mesh(std::uint64_t seed)> mesh);
// A closed triangle mesh whose two poles have valence n; a closed prism of two n-gons
// (parts/a2_subdivision_catalog.cpp).
Mesh bipyramid(int n);
Mesh prism(int n);

}  // namespace entries

}  // namespace dgp::grader
