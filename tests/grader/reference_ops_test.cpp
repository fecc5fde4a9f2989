// Prerequisite independence with submissions: a submission's build links a second runner on
// the reference's local operations (<build>/dgp-runner-reference-ops), the Loop tests run
// there, and a Loop that reaches for the rest of the reference through the registry finds
// nothing: it scores 0 without harming the judge.
#include <fstream>

#include "grader/grade.h"
#include "grader/submission.h"
#include "grader/submission_internal.h"
#include "sandbox_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

// A submission folder whose student/subdivision.cpp is hostile/submissions/<name>.cpp.
fs::path subdivision_submission(const TempDir& dir, const std::string& name) {
  const fs::path folder = dir.path / "submission";
  fs::create_directories(folder / "student");
  std::ofstream(folder / "student" / "subdivision.cpp", std::ios::binary) << read_text(
      fs::path(DGP_SOURCE_DIR) / "tests" / "grader" / "hostile" / "submissions" / (name + ".cpp"));
  return folder;
}

}  // namespace

TEST_CASE("the submission recipe's reference objects are its local operations and nothing else",
          "[grader][reference_ops]") {
  const auto& objects = detail::submission_config().reference_local_ops_objects;
  REQUIRE(objects.size() >= 2);  // the operations and the registrar
  std::size_t registrars = 0;
  for (const std::string& object : objects) {
    INFO(object);
    CHECK(contains(object, "dgp_reference_local_ops"));
    const bool registrar = contains(object, "/track_side.cpp.o");
    registrars += registrar;
    CHECK((registrar || contains(object, "/reference/local_ops/")));
  }
  CHECK(registrars == 1);
}

TEST_CASE("a submission's build links its runner on the reference's local operations too",
          "[grader][reference_ops]") {
  TempDir dir;
  const fs::path folder = dir.path / "submission";
  fs::create_directories(folder / "student");
  fs::copy_file(fs::path(DGP_SOURCE_DIR) / "student" / "subdivision.cpp",
                folder / "student" / "subdivision.cpp");
  const SubmissionBuild build = build_submission(folder, dir.path / "work");
  INFO(build.message);
  REQUIRE(build.ok);
  CHECK(build.reference_ops_runner == fs::path(build.runner.string() + "-reference-ops"));
  CHECK(fs::is_regular_file(build.reference_ops_runner));
}

TEST_CASE(
    "hostile: a Loop borrowed from the registry on the reference's local operations "
    "scores 0",
    "[hostile][grade][reference_ops]") {
  TempDir dir;
  GradeOptions options;
  options.submission = subdivision_submission(dir, "reference_ops_loop");
  options.only = "A2.loop.*";
  options.work_dir = dir.path / "work";
  const GradeReport report = grade(options);
  INFO(report.build_output);
  REQUIRE_FALSE(report.build_failed);
  REQUIRE(report.tests.size() >= 8);
  CHECK(report.score() == 0);
  std::size_t threw = 0, crashed = 0;
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    threw += contains(test.output,
                      "track reference has no loop_subdivide (this program links "
                      "only its local operations)");
    // SIGSEGV; in the ASan build the sanitizer reports the SEGV and exits instead.
    crashed += contains(test.reason, "SIGSEGV") || contains(test.output, "AddressSanitizer: SEGV");
  }
  CHECK(threw > 0);    // one level: through the registry, a clear error
  CHECK(crashed > 0);  // two levels: the null member, a crash of the runner only
}
