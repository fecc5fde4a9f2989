// Part A2's judge: the reference's result (computed here, or stored in tests/expected), the
// task of the test's scheme, and judge_subdivision() on what came back; and its replay.

#include "grader/parts/a2_subdivision.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <glm/geometric.hpp>

#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/part.h"
#include "grader/parts/parts.h"
#include "grader/raw_dump.h"
#include "grader/runner.h"
#include "mesh/compare.h"
#include "mesh/errors.h"
#include "mesh/geometry.h"
#include "mesh/io.h"
#include "mesh/validate.h"

namespace dgp::grader {
namespace {

// The test's levels: its last "levels=" setting, else the scheme's default, read through
// the scheme's options schema (1 for a scheme without the option). \throw InvalidInput
// for a value the schema refuses.
int levels_of(const SubdivisionSpec& spec) {
  for (const OptionInfo& option : spec.scheme->options()) {
    if (option.spec.name != "levels") continue;
    std::string value = option.default_value;
    for (const std::string& setting : spec.settings) {
      const auto [key, text] = split_assignment(setting);
      if (key == "levels") value = std::string(text);
    }
    return options_detail::parse_int(option.spec, value);
  }
  return 1;
}

// The reference's scheme on a copy of `input` with `settings`, the reference's local
// operations under it. \throw Error when it is not linked or fails.
Mesh reference_result(const TestCase& test, const Mesh& input,
                      const std::vector<std::string>& settings) {
  if (!reference_available())
    throw Error("subdivision_expected: " + test.id +
                ": the reference is not linked into this program");
  Mesh mesh = input;
  OpsOptions options;
  options.track = &reference_track();
  Ops ops(mesh, options);
  try {
    subdivision_spec(test).scheme->run(reference_track(), ops, settings);
  } catch (const std::exception& error) {
    throw Error("subdivision_expected: " + test.id + ": the reference failed: " + error.what());
  }
  return mesh;
}

class SubdivisionGrader final : public PartGrader {
 public:
  std::string_view name() const override { return kSubdivisionPart; }

  Verdict grade(const TestCase& test, const Mesh& input,
                const PartContext& context) const override {
    const Expected expected = expected_for(test, input, context);
    const std::optional<Mesh> previous = subdivision_previous_level(test, input);
    ResultBundle bundle;
    // Room for the result: 256 bytes per element of the reference's result.
    const Mesh& m = expected.mesh;
    const std::size_t items = (m.n_vertices() + m.n_edges() + m.n_faces()) / 64 + 1;
    if (auto failed = send_task(task_of(test, context.track), context, items, bundle))
      return *failed;
    SubdivisionResult yours;
    Mesh your_mesh;
    try {
      yours = subdivision_result(bundle.result);
      your_mesh = raw_dump_from_bytes(bundle.raw_dump, "the runner's raw dump");
    } catch (const IOError& error) {
      return garbled_result(error);
    }
    return judge_subdivision(test, expected.mesh, previous ? &*previous : nullptr, yours,
                             your_mesh);
  }

  Expected expected(const TestCase& test, const Mesh& input) const override {
    return subdivision_expected(test, input);
  }

  // The test's scheme run by the track in this process, judged like the grader.
  ReplayVerdict replay(const TestCase& test, const Mesh& input,
                       const ReplayContext& context) const override {
    const Expected expected = context.expected_from_files
                                  ? load_expected(test, input, context.expected_dir)
                                  : subdivision_expected(test, input);
    write_mesh(expected.mesh, (context.dir / (test.id + ".expected.obj")).string());
    const Task task = task_of(test, context.track);
    write_task(task, context.dir / "task.json");
    Mesh yours = input;
    const SubdivisionResult result = subdivision_result(execute_task(task, yours));
    print_replay_heading(test, context.input_path);
    std::cout << "ran: " << to_string(result.status) << '\n';
    const std::string yours_path = (context.dir / (test.id + ".yours.obj")).string();
    if (validate(yours).ok()) write_mesh(yours, yours_path);
    const std::optional<Mesh> previous = subdivision_previous_level(test, input);
    const Verdict verdict =
        judge_subdivision(test, expected.mesh, previous ? &*previous : nullptr, result, yours);
    return {print_replay_verdict(verdict),
            std::filesystem::exists(yours_path) ? yours_path : context.input_path};
  }

 private:
  static Task task_of(const TestCase& test, const std::string& track) {
    const SubdivisionSpec& spec = subdivision_spec(test);
    Task task = make_task(test, track);
    set_subdivision_task(task, {std::string(spec.scheme->name), spec.settings});
    return task;
  }
};

}  // namespace

const SubdivisionSpec& subdivision_spec(const TestCase& test) {
  if (const SubdivisionSpec* spec = std::any_cast<SubdivisionSpec>(&test.spec)) return *spec;
  throw InvalidInput("subdivision_spec: " + test.id + " is not a test of part A2 (subdivision)");
}

bool is_subdivision_test(const TestCase& test) {
  return std::any_cast<SubdivisionSpec>(&test.spec);
}

std::optional<Mesh> subdivision_previous_level(const TestCase& test, const Mesh& input) {
  const SubdivisionSpec& spec = subdivision_spec(test);
  const int levels = levels_of(spec);
  if (levels <= 1) return input;
  if (!reference_available()) return std::nullopt;
  std::vector<std::string> settings;
  for (const std::string& s : spec.settings)
    if (s.rfind("levels=", 0) != 0) settings.push_back(s);
  settings.push_back("levels=" + std::to_string(levels - 1));
  return reference_result(test, input, settings);
}

Expected subdivision_expected(const TestCase& test, const Mesh& input) {
  Expected expected;
  expected.mesh = reference_result(test, input, subdivision_spec(test).settings);
  return expected;
}

// ---- judge_subdivision ----
namespace {

bool has_setting(const SubdivisionSpec& spec, std::string_view setting) {
  for (const std::string& s : spec.settings)
    if (s == setting) return true;
  return false;
}

std::string point(const glm::dvec3& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return out.str();
}

std::string index_list(const std::vector<Index>& indices) {
  std::string text;
  for (Index i : indices) text += (text.empty() ? "" : ", ") + std::to_string(i);
  return text;
}

// The edge of `mesh` joining a and b, as a halfedge from a; null when there is none.
Halfedge halfedge_between(const Mesh& mesh, Index a, Index b) {
  for (Halfedge h : mesh.vertex(a).outgoing())
    if (h.tip().index() == b) return h;
  return {};
}

// The rule of `scheme` for an old vertex v of the mesh the last level started from.
std::string vertex_rule(const SubdivisionSpec& spec, Vertex v) {
  const std::string_view scheme = spec.scheme->name;
  if (scheme == "linear_subdivide") return "old vertex: unchanged";
  if (v.is_boundary()) {
    if (scheme == "loop_subdivide" && has_setting(spec, "fixed_boundary=true"))
      return "boundary vertex with fixed_boundary: unchanged";
    const Halfedge out = v.halfedge();  // v's outgoing boundary halfedge
    return "boundary vertex: 1/8, 3/4, 1/8 of boundary neighbours " +
           std::to_string(out.prev().vertex().index()) + ", itself, " +
           std::to_string(out.tip().index());
  }
  const std::string n = std::to_string(v.degree());
  if (scheme == "catmull_clark_subdivide")
    return "interior vertex of valence " + n + ": (Q + 2R + (" + n + " - 3)S)/" + n;
  if (has_setting(spec, "weights=loop"))
    return "interior vertex of valence " + n + ", weights=loop: 1 - n*beta of itself, beta of " +
           "each neighbour, beta = (5/8 - (3/8 + cos(2 pi/" + n + ")/4)^2)/" + n;
  return "interior vertex of valence " + n + ", Warren's weights: 1 - n*u of itself, u of each " +
         "neighbour, u = " + (v.degree() == 3 ? std::string("3/16") : "3/(8*" + n + ")");
}

// Which vertex the reference's vertex r is, told against `previous` (the mesh the last
// level started from, whose vertices the reference keeps first), with its rule.
std::string explain(const SubdivisionSpec& spec, const Mesh& expected, Index r,
                    const Mesh& previous) {
  const Index old_count = Index(previous.vertex_slots());
  const std::string_view scheme = spec.scheme->name;
  if (r < old_count) {
    const Vertex v = previous.vertex(r);
    std::vector<Index> around;
    for (Vertex w : v.neighbors()) around.push_back(w.index());
    return "it is old vertex " + std::to_string(r) + " (old neighbours " + index_list(around) +
           "); rule: " + vertex_rule(spec, v);
  }
  std::vector<Index> ends;
  for (Vertex w : expected.vertex(r).neighbors())
    if (w.index() < old_count) ends.push_back(w.index());
  if (ends.size() == 2) {
    const Halfedge h = halfedge_between(previous, ends[0], ends[1]);
    const std::string edge = std::to_string(ends[0]) + "-" + std::to_string(ends[1]);
    if (h.is_null()) return "it lies between old vertices " + edge;
    const bool boundary = h.edge().is_boundary();
    std::string rule;
    if (scheme == "linear_subdivide" || boundary) {
      rule = boundary ? "boundary edge point: the midpoint" : "edge point: the midpoint";
    } else if (scheme == "catmull_clark_subdivide") {
      rule = "edge point: the average of the two ends and the two adjacent face points";
    } else {
      rule = "edge point: 3/8, 3/8 of the ends " + edge + ", 1/8, 1/8 of the opposite corners " +
             std::to_string(h.next().tip().index()) + ", " +
             std::to_string(h.twin().next().tip().index());
    }
    return "it is the edge point of old edge " + edge + " (old neighbours " + index_list(ends) +
           "); rule: " + rule;
  }
  // A face point: the corners of its old face are the ends of its edge points' old edges.
  std::vector<Index> corners;
  for (Vertex e : expected.vertex(r).neighbors())
    for (Vertex w : e.neighbors())
      if (w.index() < old_count &&
          std::find(corners.begin(), corners.end(), w.index()) == corners.end())
        corners.push_back(w.index());
  return "it is the face point of the old face with corners " + index_list(corners) +
         "; rule: face point: the centroid of those corners";
}

Verdict failed_run(const SubdivisionResult& yours) {
  switch (yours.status) {
    case OutcomeStatus::NotImplemented:
      return {false, "not implemented", student_message(yours.message)};
    case OutcomeStatus::Threw: return {false, "threw an exception", student_message(yours.message)};
    default: {
      const bool broke = yours.stop_reason == OpsStopped::Reason::InvariantBroken;
      const bool outside = yours.stop_reason == OpsStopped::Reason::OutsideOps;
      return {false,
              broke     ? "broke an invariant"
              : outside ? "changed the mesh outside Ops"
                        : "stopped",
              student_message(yours.message)};
    }
  }
}

struct Match {
  CompareResult connectivity;
  double max_distance = 0;
};

// Your vertex of each expected vertex, from a connectivity match.
std::vector<Index> expected_to_yours(const CompareResult& match, const Mesh& expected) {
  std::vector<Index> inverse(expected.vertex_slots(), kNoIndex);
  for (std::size_t y = 0; y < match.vertex_map.size(); ++y)
    if (match.vertex_map[y] != kNoIndex) inverse[match.vertex_map[y]] = Index(y);
  return inverse;
}

double max_distance(const Mesh& yours, const Mesh& expected, const std::vector<Index>& map) {
  double worst = 0;
  for (Vertex v : expected.vertices())
    if (map[v.index()] != kNoIndex)
      worst = std::max(worst, glm::length(yours.vertex(map[v.index()]).position() - v.position()));
  return worst;
}

}  // namespace

Verdict judge_subdivision(const TestCase& test, const Mesh& expected, const Mesh* previous,
                          const SubdivisionResult& yours, const Mesh& your_mesh) {
  if (yours.status != OutcomeStatus::Returned) return failed_run(yours);
  if (std::optional<Verdict> problem = whole_mesh_problem(your_mesh, expected)) return *problem;
  if (your_mesh.vertex_slots() == 0 || your_mesh.is_erased(ElementKind::Vertex, 0) ||
      your_mesh.vertex(0).is_isolated())
    return {false, "connectivity differs",
            "your vertex 0 (old vertex 0, which every scheme "
            "keeps) is gone or has no edge"};
  // Old vertex 0 is kept by every scheme: every halfedge out of yours is tried against the
  // reference's, and of the matches (a symmetric mesh has several) the closest is judged.
  CompareOptions connectivity;
  connectivity.compare_positions = false;
  std::optional<Match> best, closest_miss;
  for (Halfedge h : your_mesh.vertex(0).outgoing()) {
    CompareResult r =
        compare_meshes(your_mesh, h, expected, expected.vertex(0).halfedge(), connectivity);
    if (!r.equal) {
      if (!closest_miss || r.matched_halfedges > closest_miss->connectivity.matched_halfedges)
        closest_miss = Match{std::move(r), 0};
      continue;
    }
    const double d = max_distance(your_mesh, expected, expected_to_yours(r, expected));
    if (!best || d < best->max_distance) best = Match{std::move(r), d};
  }
  if (!best)
    return {false, "connectivity differs",
            "your result is not the reference's mesh up to renumbering (walked from old vertex "
            "0): " +
                closest_miss->connectivity.mismatch};
  const double diagonal = std::max(bounding_box(expected).diagonal(), 1e-300);
  const double tolerance = test.position_tolerance * diagonal;
  if (best->max_distance <= tolerance) return {true, "passed", ""};
  const std::vector<Index> map = expected_to_yours(best->connectivity, expected);
  for (Vertex v : expected.vertices()) {
    const glm::dvec3 p = your_mesh.vertex(map[v.index()]).position();
    const double d = glm::length(p - v.position());
    if (!(d <= tolerance)) {
      std::ostringstream details;
      details << "your vertex " << map[v.index()] << " is at " << point(p)
              << ", the reference's vertex " << v.index() << " at " << point(v.position())
              << " (distance " << d << ", tolerance " << tolerance << ")";
      if (previous)
        details << ": " << explain(subdivision_spec(test), expected, v.index(), *previous);
      return {false, "positions differ", details.str()};
    }
  }
  return {false, "positions differ", "a position is not a number"};
}

const PartGrader& a2_subdivision_grader() {
  static const SubdivisionGrader grader;
  return grader;
}

}  // namespace dgp::grader
