#include "grader/expected.h"

#include <cmath>
#include <fstream>

#include "grader/generators.h"
#include "grader/part.h"
#include "grader/protocol_json.h"
#include "grader/runner.h"
#include "mesh/builder.h"
#include "mesh/errors.h"
#include "mesh/soup.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

// A fingerprint of the input, so a stale expected file (made from another input) is caught.
json input_summary(const Mesh& input) {
  double sum = 0;
  for (Vertex v : input.vertices()) sum += v.position().x + 2 * v.position().y + 3 * v.position().z;
  return {{"vertices", input.n_vertices()},
          {"edges", input.n_edges()},
          {"faces", input.n_faces()},
          {"checksum", sum}};
}

bool same_summary(const json& stored, const json& now) {
  if (stored.value("vertices", -1) != now["vertices"].get<long>() ||
      stored.value("edges", -1) != now["edges"].get<long>() ||
      stored.value("faces", -1) != now["faces"].get<long>())
    return false;
  const double a = stored.value("checksum", 0.0), b = now["checksum"].get<double>();
  return std::abs(a - b) <= 1e-9 * (1 + std::abs(b));
}

json mesh_to_json(const Mesh& mesh) {
  const PolygonSoup soup = to_soup(mesh);
  json positions = json::array(), faces = json::array();
  for (const glm::dvec3& p : soup.positions) positions.push_back(to_json(p));
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const auto face = soup.face(f);
    faces.push_back(std::vector<Index>(face.begin(), face.end()));
  }
  return {{"positions", positions}, {"faces", faces}};
}

Mesh mesh_from_json(const json& j) {
  PolygonSoup soup;
  for (const json& p : member(j, "positions"))
    soup.positions.push_back(position_from_json(p, "positions"));
  for (const json& face : member(j, "faces")) soup.add_face(face.get<std::vector<Index>>());
  BuildResult built = build_mesh(soup);  // throws BuildError (an Error) on a corrupt soup
  return std::move(built.mesh);
}

// Positions in the files keep 12 significant digits: far inside the tolerances the runner
// locates vertices with (1e-7 of the diagonal) and the judge compares with (1e-9), and it
// keeps the committed files small.
double rounded(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(x))));
  return std::round(x * scale) / scale;
}

glm::dvec3 rounded(const glm::dvec3& p) { return {rounded(p.x), rounded(p.y), rounded(p.z)}; }

Expected rounded_copy(const Expected& expected) {
  Expected copy;
  copy.operations = expected.operations;
  for (OperationSpec& op : copy.operations)
    op.from = rounded(op.from), op.to = rounded(op.to), op.offset = rounded(op.offset);
  copy.outcomes = expected.outcomes;
  for (Outcome& outcome : copy.outcomes) {
    if (outcome.element)
      for (glm::dvec3& p : outcome.element->positions) p = rounded(p);
  }
  copy.mesh = expected.mesh;
  for (Vertex v : copy.mesh.vertices()) v.set_position(rounded(v.position()));
  return copy;
}

}  // namespace

bool reference_available() {
  for (std::string_view name : linked_tracks()) {
    if (name == "reference") return true;
  }
  return false;
}

Mesh make_input(const TestCase& test) { return canonical(test.make_mesh(test.seed)); }

Task make_task(const TestCase& test, const std::string& track) {
  Task task;
  task.test = test.id;
  task.part = test.part;
  task.track = track;
  task.local_ops_track = test.local_ops_track;
  task.checked = true;
  return task;
}

Expected compute_expected(const TestCase& test, const Mesh& input) {
  return part_grader(test.part).expected(test, input);
}

Expected load_expected(const TestCase& test, const Mesh& input, const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / (test.id + ".json");
  std::ifstream in(path);
  if (!in)
    throw IOError(path.string(), "", "no expected results for " + test.id + " (missing file)");
  try {
    const json j = json::parse(in);
    if (!same_summary(member(j, "input"), input_summary(input)))
      throw Error("made from another input (stale); run dgp grade --regenerate-expected");
    Expected expected;
    for (const json& op : member(j, "operations"))
      expected.operations.push_back(operation_from_json(op));
    for (const json& o : member(j, "outcomes")) expected.outcomes.push_back(outcome_from_json(o));
    if (expected.outcomes.size() != expected.operations.size())
      throw Error("one outcome per operation expected");
    expected.mesh = mesh_from_json(member(j, "mesh"));
    return expected;
  } catch (const std::exception& error) {
    throw IOError(path.string(), "", error.what());
  }
}

void save_expected(const TestCase& test, const Mesh& input, const Expected& expected,
                   const std::filesystem::path& dir) {
  if (test.visibility != Visibility::Visible)
    throw InvalidInput("save_expected: " + test.id +
                       " is not visible; its data stays out of the tree");
  const Expected stored = rounded_copy(expected);
  json operations = json::array(), outcomes = json::array();
  for (const OperationSpec& op : stored.operations) operations.push_back(to_json(op));
  for (const Outcome& outcome : stored.outcomes) outcomes.push_back(to_json(outcome));
  const json j = {
      {"test", test.id},          {"seed", test.seed},    {"input", input_summary(input)},
      {"operations", operations}, {"outcomes", outcomes}, {"mesh", mesh_to_json(stored.mesh)}};
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / (test.id + ".json");
  std::ofstream out(path, std::ios::trunc);
  out << j.dump() << '\n';
  if (!out) throw IOError(path.string(), "", "cannot be written");
}

std::filesystem::path default_expected_dir() { return DGP_EXPECTED_DIR; }

std::vector<std::filesystem::path> regenerate_expected(const std::filesystem::path& dir,
                                                       const std::string& only) {
  std::vector<std::filesystem::path> written;
  for (const TestCase& test : select_tests(only)) {
    if (test.visibility != Visibility::Visible) continue;
    const Mesh input = make_input(test);
    save_expected(test, input, compute_expected(test, input), dir);
    written.push_back(dir / (test.id + ".json"));
  }
  return written;
}

}  // namespace dgp::grader
