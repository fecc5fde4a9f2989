#pragma once
// A point common to two primitives already known to intersect (decided exactly elsewhere),
// for reports: found in floating point as the closest pair among a few candidates, so it is
// approximate but always finite. Internal to src/query.

#include <array>

#include <glm/vec3.hpp>

namespace dgp::query {

using TriangleCorners = std::array<glm::dvec3, 3>;

// A point of both triangles.
glm::dvec3 witness_point(const TriangleCorners& s, const TriangleCorners& t);
// A point of both segment s0-s1 and triangle t.
glm::dvec3 witness_point(const glm::dvec3& s0, const glm::dvec3& s1, const TriangleCorners& t);
// A point inside both triangles (e0, e1, a) and (e0, e1, b), folded flat onto each other
// (coplanar, a and b on the same side of e0-e1), off their shared edge where possible.
glm::dvec3 folded_witness_point(const glm::dvec3& e0, const glm::dvec3& e1, const glm::dvec3& a,
                                const glm::dvec3& b);

}  // namespace dgp::query
