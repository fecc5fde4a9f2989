# The framework's geometric queries (DESIGN.md: src/query): closest points, the triangle
# BVH (nearest point, rays), inside/outside, mesh-to-mesh distances, exact predicates and
# mesh-mesh intersection. Namespace dgp::query.
# GMP (Debian libgmp-dev) backs the exact predicates' rare exact path.
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
add_library(dgp_query
  closest_point.cpp
  ray.cpp
  bvh.cpp
  bvh_query.cpp
  inside.cpp
  distance.cpp
  predicates.cpp
  triangle_intersection.cpp
  witness_point.cpp
  self_intersection.cpp
)
target_link_libraries(dgp_query PUBLIC dgp_mesh PRIVATE PkgConfig::GMPXX)
