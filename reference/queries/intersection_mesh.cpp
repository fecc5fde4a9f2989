// Reference solutions of A6 §7.2 and §7.3: the face pairs of a mesh that intersect away
// from what they share, by trying every pair and through the BVH of §4 (a walk over pairs
// of nodes whose boxes overlap).
#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "assignment/track.h"
#include "queries_common.h"

namespace dgp::reference {

using glm::dvec3;

namespace {

// A face's corners and their vertex indices, in the same order.
struct Corners {
  std::array<dvec3, 3> at;
  std::array<Index, 3> id;
};

std::vector<Corners> triangles_of(const char* function, const Mesh& mesh) {
  a6::require_triangle_mesh(function, mesh);
  std::vector<Corners> corners(mesh.face_slots());
  for (Face f : mesh.faces()) {
    const Halfedge h = f.halfedge();
    const Vertex v[3] = {h.vertex(), h.tip(), h.next().tip()};
    for (int k = 0; k < 3; ++k) {
      a6::require_finite(function, {v[k].position()});
      corners[f.index()].at[k] = v[k].position();
      corners[f.index()].id[k] = v[k].index();
    }
  }
  return corners;
}

// Where vertex `id` sits among t's corners, or -1.
int corner_of(const Corners& t, Index id) {
  for (int k = 0; k < 3; ++k)
    if (t.id[k] == id) return k;
  return -1;
}

// Faces sharing edge (u, v), third corners a and b: they overlap beyond the edge only when
// folded flat, a and b in one plane with the edge and on the same side of it.
bool folded_onto(const dvec3& u, const dvec3& v, const dvec3& a, const dvec3& b) {
  const dvec3 na = glm::cross(v - u, a - u), nb = glm::cross(v - u, b - u);
  return glm::dot(na, b - u) == 0 && glm::dot(na, nb) > 0;
}

bool faces_intersect(const Corners& s, const Corners& t) {
  int shared = 0, in_s[3] = {-1, -1, -1};  // in_s[k]: where t's corner k is in s
  for (int k = 0; k < 3; ++k)
    if ((in_s[k] = corner_of(s, t.id[k])) >= 0) ++shared;
  const auto& p = s.at;
  const auto& q = t.at;
  if (shared == 0) return triangles_intersect(p[0], p[1], p[2], q[0], q[1], q[2]);
  if (shared == 3) return true;  // the same triangle twice
  if (shared == 1) {
    const int k = in_s[0] >= 0 ? 0 : in_s[1] >= 0 ? 1 : 2, j = in_s[k];
    const dvec3 degenerate[2] = {p[(j + 1) % 3], p[(j + 2) % 3]};
    const dvec3 other[2] = {q[(k + 1) % 3], q[(k + 2) % 3]};
    // The side opposite the shared corner, as a zero-area triangle, against the other face.
    return triangles_intersect(degenerate[0], degenerate[1], degenerate[1], q[0], q[1], q[2]) ||
           triangles_intersect(other[0], other[1], other[1], p[0], p[1], p[2]);
  }
  const int k = in_s[0] < 0 ? 0 : in_s[1] < 0 ? 1 : 2;      // t's corner off the shared edge
  const int j = 3 - in_s[(k + 1) % 3] - in_s[(k + 2) % 3];  // s's corner off it
  return folded_onto(q[(k + 1) % 3], q[(k + 2) % 3], p[j], q[k]);
}

bool boxes_overlap(const BvhNode& x, const BvhNode& y) {
  for (int k = 0; k < 3; ++k)
    if (x.box_max[k] < y.box_min[k] || y.box_max[k] < x.box_min[k]) return false;
  return true;
}

const BvhNode& node_at(const Bvh& bvh, Index i) {
  if (i >= bvh.nodes.size())
    throw InvalidInput("self_intersections_bvh: node " + std::to_string(i) + " is out of range");
  return bvh.nodes[i];
}

void add_pair(std::vector<FacePair>& pairs, Index f, Index g) {
  pairs.push_back(f < g ? FacePair{f, g} : FacePair{g, f});
}

}  // namespace

std::vector<FacePair> self_intersections_naive(const Mesh& mesh) {
  const std::vector<Corners> corners = triangles_of("self_intersections_naive", mesh);
  std::vector<Index> faces;
  for (Face f : mesh.faces()) faces.push_back(f.index());
  std::vector<FacePair> pairs;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; j < faces.size(); ++j)
      if (faces_intersect(corners[faces[i]], corners[faces[j]]))
        add_pair(pairs, faces[i], faces[j]);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<FacePair> self_intersections_bvh(const Mesh& mesh, const Bvh& bvh) {
  const std::vector<Corners> corners = triangles_of("self_intersections_bvh", mesh);
  if (bvh.nodes.empty()) throw InvalidInput("self_intersections_bvh: the BVH has no nodes");
  std::vector<FacePair> pairs;
  std::vector<std::pair<Index, Index>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const BvhNode &x = node_at(bvh, i), &y = node_at(bvh, j);
    if (!boxes_overlap(x, y)) continue;
    if (x.count == 0 || y.count == 0) {
      // Open an inner node: a node against itself becomes its children against
      // themselves and each other.
      if (i == j) {
        stack.insert(stack.end(), {{x.left, x.left}, {x.right, x.right}, {x.left, x.right}});
      } else if (x.count == 0) {
        stack.insert(stack.end(), {{x.left, j}, {x.right, j}});
      } else {
        stack.insert(stack.end(), {{i, y.left}, {i, y.right}});
      }
      continue;
    }
    if (std::size_t(x.first) + x.count > bvh.faces.size() ||
        std::size_t(y.first) + y.count > bvh.faces.size())
      throw InvalidInput("self_intersections_bvh: a leaf's faces are out of range");
    for (Index a = x.first; a < x.first + x.count; ++a)
      for (Index b = i == j ? a + 1 : y.first; b < y.first + y.count; ++b) {
        const Index f = bvh.faces[a], g = bvh.faces[b];
        if (f >= corners.size() || g >= corners.size() || mesh.face(f).is_erased() ||
            mesh.face(g).is_erased())
          throw InvalidInput("self_intersections_bvh: the BVH lists a face the mesh does not have");
        if (f != g && faces_intersect(corners[f], corners[g])) add_pair(pairs, f, g);
      }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace dgp::reference
