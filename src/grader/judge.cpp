// What the parts' judges share: the student's messages in feedback, and the whole-mesh
// checks (validity, element counts) that A1 and A2 make before comparing connectivity.

#include "grader/judge.h"

#include "mesh/validate.h"

namespace dgp::grader {
namespace {

constexpr std::size_t kShownViolations = 3;

std::string counts(const Mesh& mesh) {
  return std::to_string(mesh.n_vertices()) + " vertices, " + std::to_string(mesh.n_edges()) +
         " edges and " + std::to_string(mesh.n_faces()) + " faces";
}

std::string violations(const ValidationReport& report) {
  std::string text = "your mesh is invalid (" + std::to_string(report.total) +
                     (report.total == 1 ? " violation" : " violations") + "); the first:";
  for (std::size_t k = 0; k < report.violations.size() && k < kShownViolations; ++k)
    text += "\n  " + report.violations[k].to_string();
  return text;
}

}  // namespace

std::string student_message(std::string_view message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
    message.remove_suffix(1);
  std::size_t end = message.find('\n');
  std::string out(message.substr(0, end));
  while (end != std::string_view::npos) {
    message.remove_prefix(end + 1);
    end = message.find('\n');
    out += "\n  | ";
    out += message.substr(0, end);
  }
  return out;
}

std::optional<Verdict> whole_mesh_problem(const Mesh& your_mesh, const Mesh& expected_mesh) {
  if (const ValidationReport report = validate(your_mesh); !report.ok())
    return Verdict{false, "invalid mesh", violations(report)};
  if (your_mesh.n_vertices() != expected_mesh.n_vertices() ||
      your_mesh.n_edges() != expected_mesh.n_edges() ||
      your_mesh.n_faces() != expected_mesh.n_faces())
    return Verdict{
        false, "mesh differs",
        "your mesh has " + counts(your_mesh) + "; the reference's has " + counts(expected_mesh)};
  return std::nullopt;
}

}  // namespace dgp::grader
