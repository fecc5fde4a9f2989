// The refusal rules the feedback names (grader/parts/a1_local_ops_refusal_rules.h): one table, and
// a hidden classifier that names a rule exactly when the reference refuses, so "expected a refusal
// (rule 3: the link condition)" is never a guess.

#include "grader/parts/a1_local_ops_refusal_rules.h"

#include <map>
#include <random>

#include <catch2/catch.hpp>

#include "assignment/track.h"
#include "grader/generators.h"
#include "grader/parts/a1_local_ops_judge.h"
#include "grader/runner.h"
#include "mesh/primitives.h"

namespace dgp::grader {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Does the reference refuse `op` at halfedge h? It runs on a copy; for a face operation
// the face's halfedge is h first, as the runner sets it.
bool reference_refuses(const Mesh& mesh, LocalOp op, Index h) {
  Mesh copy = mesh;
  const Halfedge x = copy.halfedge(h);
  if (takes_face(op)) x.face().set_halfedge(x);
  OpsOptions options;
  options.track = &reference_track();
  Ops ops(copy, options);
  return !ops.apply(op->name, takes_face(op) ? ElementRef{ElementKind::Face, x.face().index()}
                                             : ElementRef{ElementKind::Edge, x.edge().index()});
}

}  // namespace

TEST_CASE("refusal rules: one table, numbered from 1 per operation", "[grader][refusal]") {
  std::map<LocalOp, int> last;
  for (const RefusalRule& rule : refusal_rules()) {
    CHECK(rule.number == last[rule.op] + 1);
    last[rule.op] = rule.number;
  }
  CHECK(last[local_op("flip_edge")] == 4);
  CHECK(last[local_op("collapse_edge")] == 7);
  CHECK(rule_text(local_op("collapse_edge"), 3) == "rule 3: the link condition");
  CHECK(rule_text(local_op("collapse_edge"), 8).empty());
  CHECK(rule_text(local_op("split_edge"), 2).empty());
  CHECK(!rule_text(local_op("split_edge"), 1).empty());
}

TEST_CASE("refusal rules: the classifier names a rule exactly when the reference refuses",
          "[grader][refusal]") {
  REQUIRE(has_refusal_classifier());
  const std::vector<std::pair<const char*, Mesh>> meshes = {
      {"tetrahedron", tetrahedron()},
      {"cube", cube()},
      {"icosphere", icosphere(1)},
      {"grid", grid(4, 4)},
      {"quad grid", grid(3, 3, false)},
      {"disk", disk(2, 6)},
      {"torus", torus(6, 4)},
      {"uv sphere", uv_sphere(6, 4)},
      {"cylinder", cylinder(6, 2)},
      {"pillow", pillow()},
      {"cut quad pillow", cut_quad_pillow()},
      {"partly triangulated grid", partly_triangulated_grid()},
      {"octahedron", octahedron()}};
  std::mt19937_64 rng(7);
  std::map<std::pair<LocalOp, int>, int> seen;
  for (const auto& [name, start] : meshes) {
    Mesh mesh = start;
    for (int step = 0; step < 300; ++step) {
      const Index h =
          Index(std::uniform_int_distribution<std::size_t>(0, mesh.n_halfedges() - 1)(rng));
      const LocalOp op =
          std::array{local_op("flip_edge"), local_op("collapse_edge"), local_op("dissolve_edge"),
                     local_op("triangulate_face"), local_op("split_edge")}[step % 5];
      if (op == local_op("triangulate_face") && mesh.halfedge(h).is_boundary()) continue;
      if (op == local_op("dissolve_edge") && mesh.halfedge(h).is_boundary())
        continue;  // its twin's face
      const int rule = refusal_rule(mesh, op, h);
      INFO(name << ", step " << step << ", " << op->name << " at h" << h << ": rule " << rule);
      CHECK((rule != 0) == reference_refuses(mesh, op, h));
      ++seen[{op, rule}];
      // Keep the mesh changing so later steps see other neighbourhoods.
      if (op == local_op("flip_edge") && rule == 0)
        reference_track().flip_edge(mesh, mesh.halfedge(h).edge());
    }
  }
  for (const auto& [key, count] : seen)
    UNSCOPED_INFO(key.first->name << " rule " << key.second << ": " << count);
  CHECK(seen[{local_op("flip_edge"), 1}] > 0);
  CHECK(seen[{local_op("flip_edge"), 3}] > 0);
  CHECK(seen[{local_op("collapse_edge"), 3}] + seen[{local_op("collapse_edge"), 2}] > 0);
  CHECK(seen[{local_op("collapse_edge"), 0}] > 0);
  CHECK(seen[{local_op("collapse_edge"), 5}] > 0);
  CHECK(seen[{local_op("split_edge"), 1}] > 0);
}

TEST_CASE("refusal rules: a missed refusal names its rule in the feedback", "[grader][refusal]") {
  const std::map<std::string, std::string> rule_of = {
      {"A1.flip.boundary_refused", "rule 1: a boundary edge"},
      {"A1.flip.degree3_refused", "rule 3: "},
      {"A1.collapse.lone_triangle_refused", "rule 1: "},
      {"A1.collapse.link_refused", "rule 3: the link condition"},
      {"A1.collapse.boundary_endpoints_refused", "rule 4: "},
      {"A1.triangulate.chord_refused", "rule 1: a fan edge already exists"},
      {"A1x.dissolve.boundary_refused", "rule 1: a boundary edge"}};
  for (TestCase& test : catalog()) {
    const auto it = rule_of.find(test.id);
    if (it == rule_of.end()) continue;
    INFO(test.id);
    const Mesh input = make_input(test);
    const Expected expected = compute_expected(test, input);
    REQUIRE(expected.outcomes.front().status == OutcomeStatus::Refused);
    LocalOpsResult yours;
    yours.outcomes = {{OutcomeStatus::Returned, ReturnedElement{ElementKind::Edge, 0, {}}, ""}};
    const Verdict verdict = judge_local_ops(test, input, expected, yours, input);
    CHECK(verdict.reason == "did not refuse");
    CHECK(contains(verdict.details, "expected a refusal (" + it->second));
  }
}

TEST_CASE("refusal rules: a refusal broken by an invariant says what was expected",
          "[grader][refusal]") {
  TestCase test;
  for (TestCase& t : catalog())
    if (t.id == "A1.collapse.link_refused") test = t;
  const Mesh input = make_input(test);
  const Expected expected = compute_expected(test, input);
  LocalOpsResult yours;
  yours.outcomes = {{OutcomeStatus::Stopped, std::nullopt,
                     "op #1 collapse_edge broke duplicate-edge at e11: e3 joins the same vertices",
                     OpsStopped::Reason::InvariantBroken}};
  const Verdict verdict = judge_local_ops(test, input, expected, yours, input);
  CHECK(verdict.reason == "did not refuse");
  CHECK(verdict.details ==
        "operation #1 (" + describe(expected.operations[0]) +
            "): expected a refusal (rule 3: the link condition), yours did not: op #1 "
            "collapse_edge broke duplicate-edge at e11: e3 joins the same vertices");
}

}  // namespace dgp::grader
