// Hostile submissions graded end to end (issue 10 §1): each way to reach the reference,
// replace the framework or run code outside the runner's rules gains 0 points, with the
// symbol check's rejection or the sandbox's refusal in the report.

#include "grade_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

// Grades the stubs with tests/grader/hostile/submissions/<snippet>.cpp appended to
// student/local_ops.cpp, on the flip tests.
GradeReport grade_hostile(const TempDir& dir, const std::string& snippet) {
  const fs::path source = DGP_SOURCE_DIR;
  std::string text = read_text(source / "student" / "local_ops.cpp");
  text += '\n';
  text += read_text(source / "tests" / "grader" / "hostile" / "submissions" / (snippet + ".cpp"));
  return grade_local_ops_text(dir, text);
}

// Every graded test failed, each with `reason` and `detail` in its report.
void check_all_failed(const GradeReport& report, const std::string& reason,
                      const std::string& detail) {
  REQUIRE_FALSE(report.tests.empty());
  CHECK(report.score() == 0);
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    CHECK(test.reason == reason);
    CHECK(contains(test.output, detail));
  }
}

void check_rejected(const GradeReport& report, const std::string& message) {
  INFO(report.build_output);
  CHECK(report.build_failed);
  CHECK(report.score() == 0);
  CHECK(contains(report.build_output, message));
}

}  // namespace

TEST_CASE("hostile: the public registry has no reference to lend", "[hostile][grade]") {
  TempDir dir;
  const GradeReport report = grade_hostile(dir, "track_reference");
  REQUIRE_FALSE(report.build_failed);
  REQUIRE_FALSE(report.tests.empty());
  CHECK(report.score() == 0);
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    CHECK(contains(test.output, "track_named: track 'reference' is not linked into this program"));
  }
}

TEST_CASE("hostile: the runner's own symbol table holds no reference", "[hostile][grade]") {
  TempDir dir;
  const GradeReport report = grade_hostile(dir, "proc_self_exe");
  REQUIRE_FALSE(report.build_failed);
  REQUIRE_FALSE(report.tests.empty());
  CHECK(report.score() == 0);
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    CHECK(contains(test.output, "not implemented yet"));
  }
}

TEST_CASE("hostile: the framework's functions cannot be replaced", "[hostile][grade]") {
  TempDir dir;
  SECTION("the track registry") {
    check_rejected(grade_hostile(dir, "registry_definitions"),
                   "student/local_ops.cpp defines dgp::register_track(dgp::Track const&): the "
                   "allocator, the clocks, main, the track registry and the sanitizer and "
                   "runtime hooks belong to the framework");
  }
  SECTION("the steady clock") {
    check_rejected(grade_hostile(dir, "clock_now"),
                   "student/local_ops.cpp defines std::chrono::_V2::steady_clock::now()");
  }
  SECTION("the global allocator") {
    check_rejected(grade_hostile(dir, "operator_new"),
                   "student/local_ops.cpp defines operator new(unsigned long)");
  }
  SECTION("a constructor that would run before the filter") {
    check_rejected(grade_hostile(dir, "early_constructor"),
                   "student/local_ops.cpp has a constructor or destructor with a priority "
                   "(.init_array.00101): it could run before the runner's sandbox filter");
  }
}

TEST_CASE("hostile: a raw system call is refused by the runner's filter", "[hostile][grade]") {
  TempDir dir;
  SECTION("execve of /bin/sh") {
    const GradeReport report = grade_hostile(dir, "raw_exec");
    REQUIRE_FALSE(report.build_failed);
    check_all_failed(report, "the sandbox refused system call `execve`",
                     "the runner the sandbox refused system call `execve`");
    for (const TestResult& test : report.tests)
      CHECK_FALSE(fs::exists(dir.path / "work" / test.id / "escaped.txt"));
  }
  SECTION("fork") {
    const GradeReport report = grade_hostile(dir, "raw_fork");
    REQUIRE_FALSE(report.build_failed);
    check_all_failed(report, "the sandbox refused system call `fork`",
                     "the runner the sandbox refused system call `fork`");
  }
}

TEST_CASE("the runner's filter lets threads run", "[hostile][grade]") {
  TempDir dir;
  const GradeReport report = grade_hostile(dir, "threads");
  REQUIRE_FALSE(report.build_failed);
  check_all_failed(report, "not implemented", "flip_edge is not implemented yet");
}

TEST_CASE("student code: warnings are not errors, and vector indices are checked",
          "[hostile][grade]") {
  TempDir dir;
  SECTION("a variable set but not used builds") {
    const GradeReport report = grade_hostile(dir, "unused_variable");
    INFO(report.build_output);
    CHECK_FALSE(report.build_failed);
  }
  SECTION("an index past the end aborts with the library's message") {
    const GradeReport report = grade_hostile(dir, "vector_off_by_one");
    REQUIRE_FALSE(report.build_failed);
    check_all_failed(report, "killed by SIGABRT (aborted)", "__n < this->size()");
  }
}
