// The release's view of this build: its function list and its catalog, hidden tests included.
#include "assignment/functions.h"
#include "grader/catalog.h"
#include "release/student.h"

namespace dgp::release {

std::filesystem::path instructor_tree() { return DGP_RELEASE_SOURCE_DIR; }

ReleaseSource instructor_source(const std::filesystem::path& tree) {
  ReleaseSource source;
  source.tree = tree;
  for (const FunctionInfo& info : assignment_functions()) {
    source.functions.push_back({std::string(info.name), std::string(info.part())});
  }
  for (const grader::TestCase& test : grader::catalog()) {
    source.tests.push_back(
        {test.id, test.assignment, test.visibility == grader::Visibility::Visible});
  }
  return source;
}

}  // namespace dgp::release
