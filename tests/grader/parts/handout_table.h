#pragma once
// What the parts' catalog tests share: a handout's table of graded tests (kept equal to
// the catalog) and an assignment's total points.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grader/catalog.h"

namespace dgp::grader {

// The rows of the handout's table of graded tests: "| `id` | points | title |".
inline std::vector<std::string> handout_rows(const std::string& handout) {
  std::ifstream in(std::string(DGP_SOURCE_DIR) + "/handouts/" + handout);
  REQUIRE(in);
  std::vector<std::string> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<!-- graded-tests", 0) == 0)
      inside = true;
    else if (line.rfind("<!-- end graded-tests", 0) == 0)
      inside = false;
    else if (inside && line.rfind("| `", 0) == 0)
      rows.push_back(line);
  }
  return rows;
}

inline std::string points_text(double points) {
  std::ostringstream out;
  out << points;
  return out.str();
}

// The total of `assignment` in the catalog (points_per_assignment).
inline double assignment_points(const std::string& assignment) {
  for (const AssignmentPoints& total : points_per_assignment(catalog()))
    if (total.assignment == assignment) return total.points;
  return 0;
}

}  // namespace dgp::grader
