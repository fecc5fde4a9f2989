// The CGAL side of the query benchmark: AABB_tree with AABB_triangle_primitive over a
// std::vector of Triangle_3, in Simple_cartesian<double> (the same doubles as ours, no
// exact predicates: CGAL's AABB distance queries do not use them either).
#include "query_cgal.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <cmath>

namespace dgp::bench {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle3 = Kernel::Triangle_3;
using Point3 = Kernel::Point_3;
using Iterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point3 point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

}  // namespace

struct CgalTree::Impl {
  std::vector<Triangle3> triangles;
  Tree tree;
};

CgalTree::CgalTree(const std::vector<query::Triangle>& triangles)
    : impl_(std::make_unique<Impl>()) {
  impl_->triangles.reserve(triangles.size());
  for (const query::Triangle& t : triangles)
    impl_->triangles.emplace_back(point(t.a), point(t.b), point(t.c));
}

CgalTree::~CgalTree() = default;

void CgalTree::build() { impl_->tree.rebuild(impl_->triangles.cbegin(), impl_->triangles.cend()); }

void CgalTree::accelerate() { impl_->tree.accelerate_distance_queries(); }

double CgalTree::closest_distance(const glm::dvec3& p) const {
  const Point3 q = point(p);
  return std::sqrt(CGAL::squared_distance(q, impl_->tree.closest_point(q)));
}

}  // namespace dgp::bench
