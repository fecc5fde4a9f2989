#pragma once
// The trusted judge's verdict, and what the parts' judges share (parts/P.cpp judge their
// own tests). Nothing the runner printed is taken as a verdict; only what it reported and
// the mesh rebuilt from its raw dump are compared.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/catalog.h"
#include "mesh/mesh.h"

namespace dgp::grader {

struct Verdict {
  bool passed = false;
  std::string reason;   // one phrase for the table: "passed", "mesh differs", ...
  std::string details;  // what differs, in plain words (a few lines)
};

// A message from the runner (the student's exception text, or the stub's) for a verdict's
// details: its first line as it is, each further line on a line of its own after "  | ",
// so no line of it can pass for one of the grader's [O(n)].
std::string student_message(std::string_view message);

// Your mesh is invalid, or its element counts differ from the expected mesh's.
std::optional<Verdict> whole_mesh_problem(const Mesh& your_mesh, const Mesh& expected_mesh);

}  // namespace dgp::grader
