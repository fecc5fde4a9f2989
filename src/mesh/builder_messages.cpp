// The builder's words: problem names, one-line problem messages and BuildError's summary.
// Messages are written only for the problems that are listed, so a soup with millions of
// problems costs one sort, not millions of strings.
#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>

#include "mesh/builder_impl.h"

namespace dgp {

const char* problem_name(BuildProblemKind kind) {
  switch (kind) {
    case BuildProblemKind::IndexOutOfRange: return "index out of range";
    case BuildProblemKind::RepeatedVertex: return "repeated vertex";
    case BuildProblemKind::TooFewVertices: return "too few vertices";
    case BuildProblemKind::NonManifoldEdge: return "non-manifold edge";
    case BuildProblemKind::InconsistentOrientation: return "inconsistent orientation";
    case BuildProblemKind::ComplexVertex: return "complex vertex";
    case BuildProblemKind::NonFiniteCoordinate: return "non-finite coordinate";
  }
  return "unknown problem";
}

namespace {

std::string error_message(const std::vector<BuildProblem>& problems, std::size_t total) {
  if (problems.empty())
    return "build_mesh: the soup has " + std::to_string(total) + " problem" +
           (total == 1 ? "" : "s");
  std::string message = "build_mesh: " + problems.front().message;
  if (total > 1)
    message +=
        " (and " + std::to_string(total - 1) + " more problem" + (total == 2 ? "" : "s") + ")";
  return message;
}

}  // namespace

BuildError::BuildError(std::vector<BuildProblem> problems, std::size_t total)
    : TopologyError(error_message(problems, total)),
      problems_(std::move(problems)),
      total_(total) {}

namespace build {
namespace {

// At most this many faces are named for an edge shared by many faces.
constexpr std::size_t kListedFaces = 8;

using EdgeKey = std::pair<Index, Index>;  // (smaller, larger) vertex

EdgeKey edge_key(const Topology& t, Index c) {
  const Index a = t.origin(c), b = t.target(c);
  return {std::min(a, b), std::max(a, b)};
}

struct Sharing {
  std::size_t count = 0;
  std::vector<Index> faces;  // the first kListedFaces, ascending
};

// The faces on each listed non-manifold edge, found in one scan of the accepted corners
// (only when such a problem is listed) [O(C log listed)].
std::map<EdgeKey, Sharing> find_sharing(const Topology& t, const std::vector<RawProblem>& listed) {
  std::map<EdgeKey, Sharing> sharing;
  for (const RawProblem& p : listed)
    if (p.kind == BuildProblemKind::NonManifoldEdge) sharing[edge_key(t, p.b)];
  if (sharing.empty()) return sharing;
  for (Index c = 0; c < t.succ.size(); ++c) {
    if (t.succ[c] == kNoIndex) continue;
    const auto it = sharing.find(edge_key(t, c));
    if (it == sharing.end()) continue;
    if (++it->second.count <= kListedFaces) it->second.faces.push_back(t.face_of(c));
  }
  return sharing;
}

// "is shared by 3 faces (7, 9, 12)".
void describe_sharing(std::ostream& out, const Sharing& sharing) {
  out << "is shared by " << sharing.count << " faces (";
  for (std::size_t i = 0; i < sharing.faces.size(); ++i) out << (i ? ", " : "") << sharing.faces[i];
  out << (sharing.count > sharing.faces.size() ? ", ...)" : ")");
}

void describe_position(std::ostream& out, const glm::dvec3& p) {
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
}

std::string format_problem(const Topology& t, const RawProblem& p,
                           const std::map<EdgeKey, Sharing>& sharing) {
  std::ostringstream out;
  if (p.face != kNoIndex && p.kind != BuildProblemKind::ComplexVertex)
    out << "face " << p.face << ": ";
  switch (p.kind) {
    case BuildProblemKind::IndexOutOfRange:
      out << "corner " << p.a << " names vertex " << p.b << " but the soup has " << t.n_vertices
          << " vertices";
      break;
    case BuildProblemKind::RepeatedVertex:
      out << "vertex " << p.vertex << " is repeated (corners " << p.a << " and " << p.b << ")";
      break;
    case BuildProblemKind::TooFewVertices:
      out << "has " << p.a << " corner" << (p.a == 1 ? "" : "s") << " but a face needs at least 3";
      break;
    case BuildProblemKind::NonManifoldEdge:
      out << "edge (" << t.origin(p.b) << ", " << t.target(p.b) << ") ";
      describe_sharing(out, sharing.at(edge_key(t, p.b)));
      break;
    case BuildProblemKind::InconsistentOrientation:
      out << "edge (" << t.origin(p.b) << ", " << t.target(p.b)
          << ") runs in the same direction as in face " << t.face_of(p.a)
          << " (inconsistent orientation)";
      break;
    case BuildProblemKind::ComplexVertex:
      out << "vertex " << p.vertex << ": faces around it form " << p.a
          << " separate fans (complex vertex), e.g. faces " << t.face_of(p.b) << " and " << p.face;
      break;
    case BuildProblemKind::NonFiniteCoordinate:
      out << "vertex " << p.vertex << ": position is not finite ";
      describe_position(out, t.soup->positions[p.vertex]);
      break;
  }
  return out.str();
}

}  // namespace

std::vector<BuildProblem> format_problems(const Topology& t, std::size_t cap) {
  // Sort an index, not the records: only the first `cap` are needed in order.
  std::vector<std::size_t> order(t.problems.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto key = [&](std::size_t i) {
    const RawProblem& p = t.problems[i];
    return std::tuple(p.face, p.vertex, int(p.kind), p.a, p.b);
  };
  const std::size_t n = std::min(cap, order.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(n), order.end(),
                    [&](std::size_t i, std::size_t j) { return key(i) < key(j); });
  std::vector<RawProblem> listed;
  listed.reserve(n);
  for (std::size_t k = 0; k < n; ++k) listed.push_back(t.problems[order[k]]);
  const auto sharing = find_sharing(t, listed);
  std::vector<BuildProblem> problems;
  problems.reserve(n);
  for (const RawProblem& p : listed)
    problems.push_back({p.kind, p.face, p.vertex, format_problem(t, p, sharing)});
  return problems;
}

}  // namespace build
}  // namespace dgp
