// A6 in the grader: the catalog's A6 entries, the query protocol round trip, grade() on the
// reference (full marks) and the stubs (0, "not implemented"), and one deliberately wrong
// answer caught by each kind of query judge.

#include <filesystem>
#include <limits>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "a6_queries_fixtures.h"
#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/grade.h"
#include "grader/parts/a6_queries_judge.h"
#include "grader/runner.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;
using namespace a6_testing;

// The first item of `kind` for which `pick` holds.
std::size_t first_item(const Answered& a, QueryKind kind,
                       const std::function<bool(const QueryAnswer&)>& pick = {}) {
  for (std::size_t k = 0; k < a.items.size(); ++k) {
    if (a.items[k].kind == kind && (!pick || pick(a.result.answers[k]))) return k;
  }
  FAIL("no query of kind " << to_string(kind));
  return 0;
}

}  // namespace

TEST_CASE("A6 catalog: ids, points and visibility", "[grader][A6]") {
  const std::vector<TestCase> a6 = select_tests("A6.*");
  double visible = 0, total = 0;
  for (const TestCase& test : a6) {
    INFO(test.id);
    CHECK(test.assignment == "A6");
    CHECK(test.part == kQueriesPart);
    CHECK(static_cast<bool>(query_spec(test).make_queries));
    total += test.points;
    if (test.visibility == Visibility::Visible) visible += test.points;
  }
  for (const char* id : {"A6.triangle.random", "A6.triangle.degenerate", "A6.triangle.on_features",
                         "A6.mesh.naive", "A6.bvh.structure", "A6.bvh.same_answers",
                         "A6.bvh.timing_ratio", "A6.ray.random", "A6.ray.degenerate"})
    CHECK(select_tests(id).size() == 1);
  CHECK(visible == 40);
  CHECK(total == (has_hidden_tests() ? 50 : 40));
}

TEST_CASE("A6 protocol: queries, answers and the BVH survive the files", "[grader][A6]") {
  const fs::path dir = fs::temp_directory_path() / ("dgp-a6-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const Answered a = answered("A6.bvh.structure");
  Task task = make_task(a.test, "student");
  set_queries_task(task, {answered("A6.ray.random").items});
  write_task(task, dir / "task.json");
  CHECK(read_task(dir / "task.json") == task);
  CHECK(queries_task(read_task(dir / "task.json")).queries == answered("A6.ray.random").items);
  RunResult result;
  set_queries_result(result, a.result);
  write_result(result, dir / "result.json");
  const QueriesResult back = queries_result(read_result(dir / "result.json"), a.items.size() + 1);
  REQUIRE(back.bvh);
  CHECK(back.bvh->boxes.size() == a.result.bvh->boxes.size());
  CHECK(back == a.result);
  // More answers than asked, or a BVH node that is not 10 numbers, is refused naming the file.
  CHECK_THROWS_AS(queries_result(read_result(dir / "result.json"), 0), IOError);
  result.payload["bvh"]["nodes"][0] = {1, 2, 3};
  write_result(result, dir / "result.json");
  CHECK_THROWS_AS(queries_result(read_result(dir / "result.json"), a.items.size()), IOError);
  fs::remove_all(dir);
}

TEST_CASE("A6 grade: the reference scores full marks, the stubs 0", "[grader][A6][grade]") {
  GradeOptions options;
  options.only = "A6.*";
  options.track = "reference";
  const GradeReport reference = grade(options);
  REQUIRE(reference.tests.size() == select_tests("A6.*").size());
  for (const TestResult& test : reference.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK(test.passed);
  }
  CHECK(reference.score() == Approx(reference.max_score()));
  options.track = "student";
  const GradeReport stubs = grade(options);
  for (const TestResult& test : stubs.tests) {
    INFO(test.id << ": " << test.output);
    CHECK(test.reason == "not implemented");
    CHECK(test.score == 0);
  }
}

TEST_CASE("A6 judge: one wrong answer is caught by each kind", "[grader][A6][judge]") {
  SECTION("closest point on a triangle: a distance off by 1e-6") {
    Answered a = answered("A6.triangle.random");
    REQUIRE(judged(a).passed);
    a.result.answers[7].distance += 1e-6;
    const Verdict verdict = judged(a);
    CHECK_FALSE(verdict.passed);
    CHECK(verdict.reason == "wrong closest point");
    CHECK(verdict.details.find("query #8") != std::string::npos);
  }
  SECTION("closest point on the mesh: the right distance on the wrong face") {
    Answered a = answered("A6.mesh.naive");
    REQUIRE(judged(a).passed);
    const std::size_t k = first_item(a, QueryKind::Mesh);
    QueryAnswer& answer = a.result.answers[k];
    answer.face = (answer.face + a.input.n_faces() / 2) % Index(a.input.n_faces());
    CHECK(judged(a).reason == "wrong closest point");
  }
  SECTION("BVH answers: a point moved along the query direction") {
    Answered a = answered("A6.bvh.same_answers");
    REQUIRE(judged(a).passed);
    QueryAnswer& answer = a.result.answers[a.items.size() - 3];  // a random point off the mesh
    answer.distance *= 1.01;
    CHECK(judged(a).reason == "wrong closest point");
  }
  SECTION("BVH structure: a face missing from the leaves, a box too small") {
    Answered a = answered("A6.bvh.structure");
    REQUIRE(judged(a).passed);
    Answered shrunk = a;
    shrunk.result.bvh->boxes[0][3] -= 1e-3;  // the root's box no longer holds everything
    CHECK(judged(shrunk).reason == "invalid BVH");
    std::vector<Index>& faces = a.result.bvh->faces;
    faces[1] = faces[0];  // face 0 twice, another face never
    const Verdict verdict = judged(a);
    CHECK(verdict.reason == "invalid BVH");
    CHECK(verdict.details.find("times in the leaves") != std::string::npos);
  }
  SECTION("rays: a clear hit reported as a miss") {
    Answered a = answered("A6.ray.random");
    REQUIRE(judged(a).passed);
    const std::size_t k = first_item(a, QueryKind::Ray, [](const QueryAnswer& answer) {
      return answer.hit && answer.u > 0.1 && answer.v > 0.1 && answer.u + answer.v < 0.9;
    });
    a.result.answers[k].hit = false;
    CHECK(judged(a).reason == "wrong hit");
  }
  SECTION("exact rays: a miss exactly on a side or at t = 0 is wrong there, not elsewhere") {
    Answered a = answered("A6.ray.exact_edges");
    REQUIRE(judged(a).passed);
    const std::size_t k = first_item(a, QueryKind::Ray, [](const QueryAnswer& answer) {
      return answer.hit && (answer.u == 0 || answer.v == 0 || answer.t == 0);
    });
    a.result.answers[k].hit = false;
    const Verdict verdict = judged(a);
    CHECK(verdict.reason == "wrong hit");
    CHECK(verdict.details.find("edges and corners belong to the triangle") != std::string::npos);
    query_spec(a.test).exact_edges = false;  // the lenient rule of the random tests lets it pass
    CHECK(judged(a).passed);
  }
  SECTION("exact rays: a NaN hit at a triangle whose first two corners coincide") {
    Answered a = answered("A6.ray.exact_edges");
    const std::size_t k =
        first_item(a, QueryKind::Ray, [&](const QueryAnswer& answer) { return !answer.hit; });
    a.result.answers[k].hit = true;
    a.result.answers[k].t = std::numeric_limits<double>::quiet_NaN();
    CHECK(judged(a).reason == "wrong hit");
  }
  SECTION("ties: the nearest point of one face returned with the other face") {
    Answered a = answered("A6.mesh.ties");
    REQUIRE(judged(a).passed);
    QueryAnswer& answer = a.result.answers[0];
    const Index half = Index(a.input.n_faces() / 2);
    answer.face = answer.face < half ? answer.face + half : answer.face - half;
    CHECK(judged(a).reason == "wrong closest point");
  }
  SECTION("bad input: returning instead of throwing InvalidInput") {
    Answered a = answered("A6.triangle.bad_input");
    REQUIRE(judged(a).passed);
    a.result.answers[0] = QueryAnswer{};
    CHECK(judged(a).reason == "accepted bad input");
  }
  SECTION("a runner that answered fewer queries than asked") {
    Answered a = answered("A6.ray.degenerate");
    a.result.answers.pop_back();
    CHECK(judged(a).reason == "incomplete result");
  }
}

}  // namespace dgp::grader

namespace dgp::grader {

TEST_CASE("A6 timing: the judge times naive and BVH runs itself", "[grader][A6][grade]") {
  TestCase strict = select_tests("A6.bvh.timing_ratio").at(0);
  strict.id = "T6.bvh.timing_unreachable";
  strict.assignment = "T6";
  query_spec(strict).min_speedup = 1e9;  // no BVH is that fast: the figure shows in the message
  register_test(strict);
  GradeOptions options;
  options.only = "T6.*";
  options.track = "reference";
  const GradeReport report = grade(options);
  REQUIRE(report.tests.size() == 1);
  const TestResult& test = report.tests[0];
  INFO(test.output);
  CHECK(test.reason == "too slow");
  CHECK(test.output.find("times as fast as closest_point_on_mesh per query, expected at least") !=
        std::string::npos);
  CHECK(test.output.find("(CPU time measured by the judge: 100 naive queries") !=
        std::string::npos);
}

TEST_CASE("A6 catalog: every test draws queries on its input", "[grader][catalog]") {
  for (const TestCase& test : catalog()) {
    if (!is_query_test(test)) continue;
    INFO(test.id);
    REQUIRE(bool(query_spec(test).make_queries));
    CHECK_FALSE(query_spec(test).make_queries(make_input(test), test.seed).empty());
  }
}

}  // namespace dgp::grader
