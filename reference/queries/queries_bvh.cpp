// Reference solutions of A6 §4 and §5: a median-split BVH over the faces and the pruned
// nearest-point walk. Written for clarity rather than speed (the framework's own BVH in
// src/query is the fast one).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "assignment/track.h"
#include "queries_common.h"

namespace dgp::reference {
namespace {

constexpr Index kLeafFaces = 8;

struct BvhBuilder {
  const Mesh& mesh;
  Bvh& bvh;
  std::vector<glm::dvec3> centroid;  // per face index

  // Builds the node over faces[begin, end) and returns its index.
  Index build(Index begin, Index end) {
    const Index slot = Index(bvh.nodes.size());
    bvh.nodes.emplace_back();
    glm::dvec3 lo(INFINITY), hi(-INFINITY), c_lo(INFINITY), c_hi(-INFINITY);
    for (Index i = begin; i < end; ++i) {
      for (const glm::dvec3& p : a6::corners(mesh.face(bvh.faces[i])))
        lo = glm::min(lo, p), hi = glm::max(hi, p);
      c_lo = glm::min(c_lo, centroid[bvh.faces[i]]), c_hi = glm::max(c_hi, centroid[bvh.faces[i]]);
    }
    bvh.nodes[slot].box_min = lo, bvh.nodes[slot].box_max = hi;
    if (end - begin <= kLeafFaces) {
      bvh.nodes[slot].first = begin, bvh.nodes[slot].count = end - begin;
      return slot;
    }
    const glm::dvec3 extent = c_hi - c_lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    const Index mid = begin + (end - begin) / 2;
    std::nth_element(bvh.faces.begin() + begin, bvh.faces.begin() + mid, bvh.faces.begin() + end,
                     [&](Index x, Index y) { return centroid[x][axis] < centroid[y][axis]; });
    const Index left = build(begin, mid);
    const Index right = build(mid, end);
    bvh.nodes[slot].left = left, bvh.nodes[slot].right = right;
    return slot;
  }
};

double box_distance(const glm::dvec3& p, const BvhNode& node) {
  const glm::dvec3 nearest = glm::clamp(p, node.box_min, node.box_max);
  return glm::length(p - nearest);
}

// \throw InvalidInput when a node index is out of range: a BVH not built for this mesh.
const BvhNode& node_at(const Bvh& bvh, Index i) {
  if (i >= bvh.nodes.size())
    throw InvalidInput("closest_point_bvh: node " + std::to_string(i) + " is out of range");
  return bvh.nodes[i];
}

}  // namespace

Bvh build_bvh(const Mesh& mesh) {
  a6::require_triangle_mesh("build_bvh", mesh);
  Bvh bvh;
  BvhBuilder builder{mesh, bvh, std::vector<glm::dvec3>(mesh.face_slots())};
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = a6::corners(f);
    builder.centroid[f.index()] = (a + b + c) / 3.0;
    bvh.faces.push_back(f.index());
  }
  builder.build(0, Index(bvh.faces.size()));
  return bvh;
}

ClosestPoint closest_point_bvh(const Mesh& mesh, const Bvh& bvh, const glm::dvec3& p) {
  a6::require_finite("closest_point_bvh", {p});
  if (mesh.n_faces() == 0) throw InvalidInput("closest_point_bvh: the mesh has no faces");
  if (bvh.nodes.empty()) throw InvalidInput("closest_point_bvh: the BVH has no nodes");
  ClosestPoint best;
  best.distance = INFINITY;
  std::vector<Index> stack{0};
  while (!stack.empty()) {
    const BvhNode& node = node_at(bvh, stack.back());
    stack.pop_back();
    if (box_distance(p, node) > best.distance) continue;  // nothing in it can be closer
    if (node.count == 0) {
      // Visit the nearer child first (pushed last), so best shrinks sooner.
      const bool left_nearer =
          box_distance(p, node_at(bvh, node.left)) <= box_distance(p, node_at(bvh, node.right));
      stack.push_back(left_nearer ? node.right : node.left);
      stack.push_back(left_nearer ? node.left : node.right);
      continue;
    }
    if (std::size_t(node.first) + node.count > bvh.faces.size())
      throw InvalidInput("closest_point_bvh: a leaf's faces are out of range");
    for (Index i = node.first; i < node.first + node.count; ++i) {
      const Face f = mesh.face(bvh.faces[i]);
      if (!f.is_triangle())  // checking only the faces visited keeps the query sublinear
        throw InvalidInput("closest_point_bvh: " + to_string(f) + " is not a triangle");
      const auto [a, b, c] = a6::corners(f);
      const ClosestPoint q = closest_point_on_triangle(p, a, b, c);
      if (q.distance < best.distance) best = {q.point, q.distance, bvh.faces[i]};
    }
  }
  return best;
}

}  // namespace dgp::reference
