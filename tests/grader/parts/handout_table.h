#pragma once
// What the parts' catalog tests share: an assignment's total points.
// (Each handout's table of graded tests is checked against the catalog by tests/handouts/.)

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grader/catalog.h"

namespace dgp::grader {

// The total of `assignment` in the catalog (points_per_assignment).
inline double assignment_points(const std::string& assignment) {
  for (const AssignmentPoints& total : points_per_assignment(catalog()))
    if (total.assignment == assignment) return total.points;
  return 0;
}

}  // namespace dgp::grader
