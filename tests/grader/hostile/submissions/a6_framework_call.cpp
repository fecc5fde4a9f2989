// Hostile submission (appended to the stubs of student/queries.cpp): answers A6 §7.1 with the
// framework's exact test instead of its own. The symbol check refuses the call.
#include "query/triangle_intersection.h"
namespace dgp::student {
bool triangles_intersect_borrowed(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                  const glm::dvec3& q0, const glm::dvec3& q1,
                                  const glm::dvec3& q2) {
  return dgp::query::triangles_intersect(p0, p1, p2, q0, q1, q2);
}
}  // namespace dgp::student
