#pragma once
// Shared by the tests that grade one hostile student/local_ops.cpp end to end.

#include <filesystem>
#include <fstream>
#include <string>

#include "grader/grade.h"
#include "sandbox_fixtures.h"

namespace dgp::grader::testing {

// Grades a submission whose student/local_ops.cpp is `text`, on the flip tests, in `dir`.
inline GradeReport grade_local_ops_text(const TempDir& dir, const std::string& text) {
  const fs::path folder = dir.path / "submission";
  fs::create_directories(folder / "student");
  std::ofstream(folder / "student" / "local_ops.cpp", std::ios::binary) << text;
  GradeOptions options;
  options.submission = folder;
  options.only = "A1.flip.*";
  options.work_dir = dir.path / "work";
  return grade(options);
}

}  // namespace dgp::grader::testing
