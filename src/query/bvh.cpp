// Building the BVH: O(n) work per level (a partition pass) and O(log n) levels, since
// every split leaves at least a quarter of the triangles on each side; the triangles are then
// moved into leaf order so a leaf's triangles are contiguous in memory.
#include "query/bvh.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/common.hpp>

#include "mesh/errors.h"

namespace dgp::query {
namespace {

constexpr std::uint32_t kLeafSize = 4;

bool is_finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::vector<Triangle> mesh_triangles(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.n_faces());
  for (Face f : mesh.faces()) {
    const Halfedge first = f.halfedge();
    const glm::dvec3 apex = first.vertex().position();
    for (Halfedge h = first.next(); h.next() != first; h = h.next())
      triangles.push_back({apex, h.vertex().position(), h.tip().position(), f.index()});
  }
  return triangles;
}

// The recursive partition. Each triangle is a 16-byte item (float centroid, input index)
// stored by value, so the partition passes stream through memory instead of chasing
// indices (float is plenty to choose a split; the boxes use the exact doubles). A node is
// split at the middle of its centroid bounds along the longest axis, one std::partition
// pass; when that leaves less than a quarter on one side it is split at the median instead
// (std::nth_element), so the depth stays O(log n) whatever the mesh. Boxes are computed
// bottom-up: a leaf from its triangles, an inner node as the union of its children.
struct TriangleBvh::Builder {
  struct Item {
    float centroid[3];
    Index index;
  };
  const std::vector<Triangle>& triangles;
  std::vector<Item> items;
  std::vector<Node>& nodes;

  Builder(const std::vector<Triangle>& input, std::vector<Node>& out)
      : triangles(input), nodes(out) {
    items.reserve(input.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
      const glm::dvec3 c = (input[i].a + input[i].b + input[i].c) / 3.0;
      items.push_back({{float(c.x), float(c.y), float(c.z)}, Index(i)});
    }
    nodes.reserve(2 * (input.size() / kLeafSize + 1));
  }

  void leaf(std::size_t slot, std::uint32_t begin, std::uint32_t end) {
    Node& node = nodes[slot];
    node.lo = node.hi = triangles[items[begin].index].a;
    for (std::uint32_t i = begin; i < end; ++i) {
      const Triangle& t = triangles[items[i].index];
      node.lo = glm::min(node.lo, glm::min(t.a, glm::min(t.b, t.c)));
      node.hi = glm::max(node.hi, glm::max(t.a, glm::max(t.b, t.c)));
    }
    node.index = begin, node.count = end - begin;
  }

  std::uint32_t split(std::uint32_t begin, std::uint32_t end) {
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = items[begin].centroid[k];
    for (std::uint32_t i = begin + 1; i < end; ++i)
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], items[i].centroid[k]),
        hi[k] = std::max(hi[k], items[i].centroid[k]);
    const float ex = hi[0] - lo[0], ey = hi[1] - lo[1], ez = hi[2] - lo[2];
    const int axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    const float middle = 0.5f * (lo[axis] + hi[axis]);
    const auto first = items.begin() + begin, last = items.begin() + end;
    const std::uint32_t cut = std::uint32_t(
        std::partition(first, last, [&](const Item& x) { return x.centroid[axis] < middle; }) -
        items.begin());
    const std::uint32_t quarter = (end - begin) / 4;
    if (cut - begin >= quarter && end - cut >= quarter) return cut;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(first, items.begin() + mid, last, [axis](const Item& x, const Item& y) {
      return x.centroid[axis] < y.centroid[axis] ||
             (x.centroid[axis] == y.centroid[axis] && x.index < y.index);
    });
    return mid;
  }

  void build(std::uint32_t begin, std::uint32_t end) {
    const std::size_t slot = nodes.size();
    nodes.emplace_back();
    if (end - begin <= kLeafSize) return leaf(slot, begin, end);
    const std::uint32_t mid = split(begin, end);
    build(begin, mid);
    const std::uint32_t right = std::uint32_t(nodes.size());
    build(mid, end);
    Node& node = nodes[slot];  // after the recursion: nodes may have been reallocated
    node.index = right;
    node.lo = glm::min(nodes[slot + 1].lo, nodes[right].lo);
    node.hi = glm::max(nodes[slot + 1].hi, nodes[right].hi);
  }
};

TriangleBvh::TriangleBvh(std::vector<Triangle> triangles) {
  if (triangles.size() >= (std::size_t(1) << 31))
    throw InvalidInput("TriangleBvh: too many triangles (" + std::to_string(triangles.size()) +
                       ")");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    if (!is_finite(t.a) || !is_finite(t.b) || !is_finite(t.c))
      throw InvalidInput("TriangleBvh: triangle " + std::to_string(i) +
                         " has a coordinate that is not finite");
  }
  if (triangles.empty()) return;
  Builder builder(triangles, nodes_);
  builder.build(0, std::uint32_t(triangles.size()));
  original_.reserve(triangles.size());
  for (const Builder::Item& item : builder.items) original_.push_back(item.index);
  position_.resize(original_.size());
  for (std::size_t i = 0; i < original_.size(); ++i) position_[original_[i]] = Index(i);
  // Into leaf order in place (following each cycle of the permutation): a second copy of
  // the triangles would cost more in fresh pages than the whole partition.
  std::vector<bool> placed(triangles.size(), false);
  for (std::size_t start = 0; start < triangles.size(); ++start) {
    if (placed[start]) continue;
    const Triangle first = triangles[start];
    for (std::size_t j = start;;) {
      placed[j] = true;
      const std::size_t source = original_[j];
      if (source == start) {
        triangles[j] = first;
        break;
      }
      triangles[j] = triangles[source];
      j = source;
    }
  }
  triangles_ = std::move(triangles);
  degenerate_.reserve(triangles_.size());
  for (const Triangle& t : triangles_)
    degenerate_.push_back(is_degenerate_triangle(t.a, t.b, t.c) ? 1 : 0);
}

TriangleBvh TriangleBvh::from_mesh(const Mesh& mesh) { return TriangleBvh(mesh_triangles(mesh)); }

}  // namespace dgp::query
