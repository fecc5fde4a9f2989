// The structure check of a student's BVH (assignment/queries.h, handout A6 §4).

#include <glm/common.hpp>

#include "grader/parts/a6_queries_judge.h"

namespace dgp::grader {
namespace {

bool contains(const std::array<double, 6>& box, const glm::dvec3& p) {
  for (int k = 0; k < 3; ++k) {
    if (!(box[std::size_t(k)] <= p[k] && p[k] <= box[std::size_t(k) + 3])) return false;
  }
  return true;
}

glm::dvec3 low(const std::array<double, 6>& b) { return {b[0], b[1], b[2]}; }
glm::dvec3 high(const std::array<double, 6>& b) { return {b[3], b[4], b[5]}; }

// Checks leaf i: its range, size, and that its box holds its faces' corners.
void check_leaf(const Mesh& mesh, const ReportedBvh& bvh, Index i, std::vector<int>& seen,
                std::vector<std::string>& problems) {
  const auto [left, right, first, count] = bvh.links[i];
  const std::string name = "leaf " + std::to_string(i);
  if (count > 8)
    problems.push_back(name + " holds " + std::to_string(count) + " faces (at most 8)");
  if (std::size_t(first) + count > bvh.faces.size()) {
    problems.push_back(name + "'s range of faces is out of range");
    return;
  }
  for (Index k = first; k < first + count; ++k) {
    const Index f = bvh.faces[k];
    if (f >= mesh.face_slots() || mesh.face(f).is_erased()) {
      problems.push_back(name + " lists face " + std::to_string(f) + ", not a face of the mesh");
      continue;
    }
    ++seen[f];
    for (Vertex v : mesh.face(f).vertices()) {
      if (!contains(bvh.boxes[i], v.position()))
        problems.push_back(name + "'s box misses a corner of face " + std::to_string(f));
    }
  }
}

}  // namespace

std::vector<std::string> bvh_problems(const Mesh& mesh, const ReportedBvh& bvh) {
  std::vector<std::string> problems;
  if (bvh.boxes.empty()) return {"it has no nodes"};
  if (bvh.faces.size() != mesh.n_faces())
    problems.push_back("faces lists " + std::to_string(bvh.faces.size()) + " entries for " +
                       std::to_string(mesh.n_faces()) + " faces");
  std::vector<int> seen(mesh.face_slots(), 0);
  std::vector<bool> reached(bvh.boxes.size(), false);
  std::vector<Index> stack{0};
  while (!stack.empty() && problems.size() < 10) {
    const Index i = stack.back();
    stack.pop_back();
    if (reached[i]) {
      problems.push_back("node " + std::to_string(i) + " is reached twice");
      break;
    }
    reached[i] = true;
    const auto [left, right, first, count] = bvh.links[i];
    if (count > 0) {
      check_leaf(mesh, bvh, i, seen, problems);
      continue;
    }
    for (Index child : {left, right}) {
      if (child >= bvh.boxes.size()) {
        problems.push_back("node " + std::to_string(i) + " has a child out of range");
        continue;
      }
      if (!contains(bvh.boxes[i], low(bvh.boxes[child])) ||
          !contains(bvh.boxes[i], high(bvh.boxes[child])))
        problems.push_back("node " + std::to_string(child) + "'s box is not inside its parent's");
      stack.push_back(child);
    }
  }
  for (Face f : mesh.faces()) {
    if (problems.size() < 10 && seen[f.index()] != 1)
      problems.push_back("face " + std::to_string(f.index()) + " appears " +
                         std::to_string(seen[f.index()]) + " times in the leaves");
  }
  return problems;
}

}  // namespace dgp::grader
