// A2 in the grader: the catalog's A2 entries cover every scheme on each kind of input, the
// payloads survive the files, grade() gives the reference full marks and the stubs 0, and
// the judge tells a connectivity mistake from a position mistake, naming the vertex, its
// old neighbours and its rule.

#include "grader/parts/a2_subdivision.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include <catch2/catch.hpp>

#include "assignment/ops.h"
#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/grade.h"
#include "grader/judge.h"
#include "grader/runner.h"
#include "handout_table.h"
#include "mesh/errors.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

TestCase test_named(const std::string& id) {
  const std::vector<TestCase> tests = select_tests(id);
  REQUIRE(tests.size() == 1);
  return tests.front();
}

// The reference's result of `test`, as its runner reports it.
struct Ran {
  TestCase test;
  Mesh input, expected, mesh;
  SubdivisionResult result;
};

Ran ran(const std::string& id, const std::string& track = "reference") {
  Ran r{test_named(id), {}, {}, {}, {}};
  r.input = make_input(r.test);
  r.expected = compute_expected(r.test, r.input).mesh;
  Task task = make_task(r.test, track);
  const SubdivisionSpec& spec = subdivision_spec(r.test);
  set_subdivision_task(task, {std::string(spec.scheme->name), spec.settings});
  r.mesh = r.input;
  r.result = subdivision_result(execute_task(task, r.mesh));
  return r;
}

Verdict judged(const Ran& r, const Mesh& mesh) {
  return judge_subdivision(r.test, r.expected, &r.input, r.result, mesh);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

int max_valence(const Mesh& mesh) {
  int most = 0;
  for (Vertex v : mesh.vertices()) most = std::max(most, v.degree());
  return most;
}

}  // namespace

TEST_CASE("A2 catalog: every scheme on closed, boundary and high-valence inputs, options varied",
          "[grader][A2][catalog]") {
  std::map<std::string, std::set<std::string>> covered;  // scheme -> what its tests cover
  for (const TestCase& test : catalog()) {
    if (!is_subdivision_test(test)) continue;
    INFO(test.id);
    CHECK(test.assignment == "A2");
    const SubdivisionSpec& spec = subdivision_spec(test);
    std::set<std::string>& what = covered[std::string(spec.scheme->name)];
    const Mesh input = make_input(test);
    bool boundary = false, polygon = false;
    for (Vertex v : input.vertices()) boundary = boundary || v.is_boundary();
    for (Face f : input.faces()) polygon = polygon || f.degree() > 4;
    what.insert(boundary ? "boundary" : "closed");
    if (polygon) what.insert("polygons");
    if (max_valence(input) >= 12) what.insert("high valence");
    for (const std::string& s : spec.settings) what.insert(s);
  }
  const std::set<std::string> common = {"closed", "boundary", "high valence", "levels=2"};
  for (const char* scheme : {"linear_subdivide", "catmull_clark_subdivide", "loop_subdivide"}) {
    INFO(scheme);
    std::set<std::string> need = common;
    if (std::string(scheme) == "loop_subdivide")
      need.insert({"weights=loop", "fixed_boundary=true"});
    else
      need.insert("polygons");
    for (const std::string& n : need) {
      INFO(n);
      CHECK(covered[scheme].count(n) == 1);
    }
  }
}

TEST_CASE("A2 protocol: the scheme and its outcome survive the files; garbage is refused",
          "[grader][A2]") {
  Task task;
  set_subdivision_task(task, {"loop_subdivide", {"levels=2", "weights=loop"}});
  CHECK(subdivision_task(task) == SubdivisionTask{"loop_subdivide", {"levels=2", "weights=loop"}});
  RunResult result;
  SubdivisionResult stopped;
  stopped.status = OutcomeStatus::Stopped;
  stopped.stop_reason = OpsStopped::Reason::InvariantBroken;
  stopped.message = "flip broke next/prev";
  set_subdivision_result(result, stopped);
  CHECK(subdivision_result(result) == stopped);
  result.payload["outcome"]["status"] = "refused";
  CHECK_THROWS_AS(subdivision_result(result), IOError);
  result.payload["outcome"] = 7;
  CHECK_THROWS_AS(subdivision_result(result), IOError);
  task.payload["settings"] = "levels=2";
  CHECK_THROWS_AS(subdivision_task(task), InvalidInput);
}

TEST_CASE("A2 grade: the reference scores full marks, the stubs 0 naming their section",
          "[grader][A2][grade]") {
  GradeOptions options;
  options.only = "A2.*";
  options.track = "reference";
  const GradeReport reference = grade(options);
  REQUIRE(reference.tests.size() >= 17);
  CHECK(reference.score() == reference.max_score());
  options.track = "student";
  const GradeReport stubs = grade(options);
  CHECK(stubs.score() == 0);
  for (const TestResult& t : stubs.tests) {
    INFO(t.id << ": " << t.output);
    CHECK(t.reason == "not implemented");
    CHECK(contains(t.output, "not implemented yet (handout A2 §"));
  }
}

TEST_CASE("A2 judge: a moved vertex is named with its old neighbours and its rule",
          "[grader][A2][judge]") {
  SECTION("Loop, a boundary vertex of a disk") {
    const Ran r = ran("A2.loop.boundary");
    REQUIRE(judged(r, r.mesh).passed);
    Mesh moved = r.mesh;
    Index b = 0;  // the first boundary vertex of the input
    while (!r.input.vertex(b).is_boundary()) ++b;
    Vertex v = moved.vertex(b);
    v.set_position(v.position() + glm::dvec3(0, 0, 0.01));
    const Verdict verdict = judged(r, moved);
    INFO(verdict.details);
    CHECK_FALSE(verdict.passed);
    CHECK(verdict.reason == "positions differ");
    const std::string i = std::to_string(b);
    CHECK(contains(verdict.details, "your vertex " + i + " "));
    CHECK(contains(verdict.details, "it is old vertex " + i + " (old neighbours "));
    CHECK(contains(verdict.details, "boundary vertex: 1/8, 3/4, 1/8"));
  }
  SECTION("Loop, an interior edge point") {
    const Ran r = ran("A2.loop.tetrahedron");
    Mesh moved = r.mesh;
    Vertex v = moved.vertex(Index(r.input.n_vertices()));  // the first edge point
    v.set_position(v.position() * 1.1);
    const Verdict verdict = judged(r, moved);
    INFO(verdict.details);
    CHECK(verdict.reason == "positions differ");
    CHECK(contains(verdict.details, "it is the edge point of old edge "));
    CHECK(contains(verdict.details, "3/8, 3/8 of the ends"));
  }
  SECTION("Catmull-Clark, a face point and an interior vertex") {
    const Ran r = ran("A2.catmull_clark.cube");
    Mesh moved = r.mesh;
    const Index face_point = Index(r.input.n_vertices() + r.input.n_edges());
    moved.vertex(face_point).set_position(moved.vertex(face_point).position() * 1.1);
    Verdict verdict = judged(r, moved);
    INFO(verdict.details);
    CHECK(contains(verdict.details, "it is the face point of the old face with corners "));
    moved = r.mesh;
    moved.vertex(2).set_position(moved.vertex(2).position() * 1.1);
    verdict = judged(r, moved);
    CHECK(contains(verdict.details, "interior vertex of valence 3: (Q + 2R + (3 - 3)S)/3"));
  }
}

TEST_CASE("A2 judge: another connectivity, or a run that did not finish, fails before positions",
          "[grader][A2][judge]") {
  const Ran r = ran("A2.loop.icosphere");
  Mesh flipped = r.mesh;
  OpsOptions options;
  options.track = &reference_track();
  Ops ops(flipped, options);
  for (Edge e : flipped.edges()) {
    if (ops.flip(e)) break;  // same counts, still valid, another mesh
  }
  Verdict verdict = judged(r, flipped);
  INFO(verdict.details);
  CHECK(verdict.reason == "connectivity differs");
  Ran stub = ran("A2.loop.icosphere", "student");
  CHECK(stub.result.status == OutcomeStatus::NotImplemented);
  verdict = judge_subdivision(stub.test, stub.expected, &stub.input, stub.result, stub.mesh);
  CHECK(verdict.reason == "not implemented");
  CHECK(contains(verdict.details, "loop_subdivide is not implemented yet (handout A2 §4)"));
  CHECK(judged(r, r.input).reason == "mesh differs");  // the input itself: other counts
}

// An A2 test's settings are valid for its scheme (functions.h check_settings).
bool valid_settings(const TestCase& test) {
  const SubdivisionSpec& spec = subdivision_spec(test);
  check_settings(*spec.scheme, spec.settings);
  return true;
}

TEST_CASE("A2 catalog: every test names an A2 scheme with settings it accepts",
          "[grader][catalog]") {
  for (const TestCase& test : catalog()) {
    if (!is_subdivision_test(test)) continue;
    INFO(test.id);
    CHECK(subdivision_spec(test).scheme->part() == "A2");
    CHECK(valid_settings(test));
  }
}

TEST_CASE("points: A2 is 65, 50 of them visible", "[grader][catalog]") {
  CHECK(assignment_points("A2") == Approx(has_hidden_tests() ? 65 : 50));
}

TEST_CASE("A2 judge: the levels come from the scheme's options schema", "[grader][A2][judge]") {
  const auto test = [](std::vector<std::string> settings) {
    return entries::subdivision_test("A2.linear.levels", "levels", TestKind::Easy, 1,
                                     "linear_subdivide", std::move(settings),
                                     [](std::uint64_t) { return cube(); });
  };
  const Mesh input = cube();
  SECTION("no setting: the default, one level, starts from the input") {
    const std::optional<Mesh> previous = subdivision_previous_level(test({}), input);
    REQUIRE(previous);
    CHECK(previous->n_faces() == 6);
  }
  SECTION("levels=2: the last level starts from one level of the reference") {
    const std::optional<Mesh> previous = subdivision_previous_level(test({"levels=2"}), input);
    REQUIRE(previous);
    CHECK(previous->n_faces() == 24);
  }
  SECTION("a value the schema refuses is bad input, naming the option") {
    CHECK_THROWS_WITH(subdivision_previous_level(test({"levels=two"}), input),
                      Catch::Contains("levels"));
    CHECK_THROWS_AS(subdivision_previous_level(test({"levels=two"}), input), InvalidInput);
  }
}

}  // namespace dgp::grader
