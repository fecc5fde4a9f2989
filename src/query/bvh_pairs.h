#pragma once
// TriangleBvh::for_each_leaf_pair: a simultaneous descent of two trees (or of one tree
// against itself) that prunes every pair of nodes whose boxes are disjoint. Included only by
// the code that instantiates it (self_intersection.cpp).

#include <utility>
#include <vector>

#include "query/bvh.h"

namespace dgp::query {
namespace bvh_pairs_detail {

template <class Node>
bool disjoint(const Node& x, const Node& y) {
  return x.hi.x < y.lo.x || y.hi.x < x.lo.x || x.hi.y < y.lo.y || y.hi.y < x.lo.y ||
         x.hi.z < y.lo.z || y.hi.z < x.lo.z;
}

// The sum of a box's extents: which of two inner nodes to descend first.
template <class Node>
double size(const Node& n) {
  return (n.hi.x - n.lo.x) + (n.hi.y - n.lo.y) + (n.hi.z - n.lo.z);
}

}  // namespace bvh_pairs_detail

template <class OnPair>
void TriangleBvh::for_each_leaf_pair(OnPair&& on) const {
  walk_leaf_pairs(*this, true, on);
}

template <class OnPair>
void TriangleBvh::for_each_leaf_pair(const TriangleBvh& other, OnPair&& on) const {
  walk_leaf_pairs(other, false, on);
}

template <class OnPair>
void TriangleBvh::walk_leaf_pairs(const TriangleBvh& other, bool same, OnPair&& on) const {
  if (nodes_.empty() || other.nodes_.empty()) return;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const Node& x = nodes_[i];
    const Node& y = other.nodes_[j];
    if (same && i == j) {  // a node against itself: each pair of its triangles once
      if (x.count > 0) {
        for (std::uint32_t k = x.index; k < x.index + x.count; ++k)
          for (std::uint32_t l = k + 1; l < x.index + x.count; ++l) on(k, l);
      } else {
        stack.push_back({i + 1, i + 1});
        stack.push_back({x.index, x.index});
        stack.push_back({i + 1, x.index});
      }
      continue;
    }
    if (bvh_pairs_detail::disjoint(x, y)) continue;
    if (x.count > 0 && y.count > 0) {
      for (std::uint32_t k = x.index; k < x.index + x.count; ++k)
        for (std::uint32_t l = y.index; l < y.index + y.count; ++l) on(k, l);
    } else if (y.count > 0 ||
               (x.count == 0 && bvh_pairs_detail::size(x) >= bvh_pairs_detail::size(y))) {
      stack.push_back({i + 1, j});  // descend x (the larger one when both are inner)
      stack.push_back({x.index, j});
    } else {
      stack.push_back({i, j + 1});
      stack.push_back({i, y.index});
    }
  }
}

}  // namespace dgp::query
