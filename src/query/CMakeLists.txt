# The framework's geometric queries (DESIGN.md: src/query): closest points, the triangle
# BVH (nearest point, rays), inside/outside, mesh-to-mesh distances. Namespace dgp::query.
add_library(dgp_query
  closest_point.cpp
  ray.cpp
  bvh.cpp
  bvh_query.cpp
  inside.cpp
  distance.cpp
)
target_link_libraries(dgp_query PUBLIC dgp_mesh)
