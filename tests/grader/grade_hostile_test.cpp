// grade() against runners that attack the way results come back (hostile/result_attacks.cpp):
// each gains 0 points, the judge finishes within its deadline and its memory stays small;
// in grade-all a student cannot take a classmate's result; and a failed build leaves no
// temporary folder behind.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "grader/grade.h"
#include "grader/grade_all.h"
#include "grader/sandbox.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path attack(const std::string& name) {
  return fs::path(DGP_HOSTILE_DIR) / ("dgp_hostile_result_" + name);
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dgp-grade-hostile-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The judge's own peak memory (this process), in MiB.
long judge_peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

struct Graded {
  GradeReport report;
  double seconds = 0;
};

Graded grade_with(const fs::path& runner, const std::string& only = "A1.flip.interior") {
  GradeOptions options;
  options.track = "reference";
  options.only = only;
  options.runner = runner;
  const auto start = Clock::now();
  Graded graded{grade(options), 0};
  graded.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return graded;
}

void check_zero(const Graded& graded, const std::string& reason, const std::string& detail) {
  REQUIRE(graded.report.tests.size() == 1);
  const TestResult& test = graded.report.tests[0];
  INFO(test.reason << "\n" << test.output);
  CHECK(graded.report.score() == 0);
  CHECK(test.reason == reason);
  CHECK(test.output.find(detail) != std::string::npos);
  // The test's limit is 10 s of runner time; the judge adds at most a second to read.
  CHECK(graded.seconds < 8);
}

}  // namespace

TEST_CASE("result files in the task folder are never read", "[grader][hostile]") {
  SECTION("named pipes as result.json and result.raw do not hang the judge") {
    check_zero(grade_with(attack("fifo")), "garbled result", "the runner sent nothing");
  }
  SECTION("a leak of the folder's path shows only the private folder") {
    const Graded graded = grade_with(attack("leak"));
    // Under rlimits alone the private folder is a host folder of its own.
    const bool hidden = sandbox_method() != SandboxMethod::RlimitsOnly;
    check_zero(graded, "exited with code 1", hidden ? "cwd /tmp/task" : "cwd ");
    CHECK(graded.report.tests[0].output.find("dgp-grade") == std::string::npos);
  }
}

TEST_CASE("a result pipe held open by an escaped process does not hang the judge",
          "[grader][hostile]") {
  check_zero(grade_with(attack("hold")), "garbled result", "announces a result text of 1000");
}

TEST_CASE("16 MiB of brackets is refused unread, deep nesting before parsing",
          "[grader][hostile]") {
  check_zero(grade_with(attack("brackets")), "result too large", "it was not read");
  check_zero(grade_with(attack("deep")), "garbled result", "nests deeper than 16 levels");
  // 16 MiB of '[' once took the judge to 1.27 GB; now it is refused at about 1 MiB.
  CHECK(judge_peak_mib() < 300);
}

TEST_CASE("a random mesh at the size limit is judged quickly", "[grader][hostile]") {
  const Graded graded = grade_with(attack("garbage"));
  REQUIRE(graded.report.tests.size() == 1);
  const TestResult& test = graded.report.tests[0];
  INFO(test.reason << "\n" << test.output);
  CHECK(graded.report.score() == 0);
  CHECK(test.reason != "garbled result");  // read in full, and judged
  CHECK(graded.seconds < 8);
  CHECK(judge_peak_mib() < 300);
}

TEST_CASE("filling the disk stops at the task's quota", "[grader][hostile]") {
  if (sandbox_method() == SandboxMethod::RlimitsOnly) {
    WARN("skipped: rlimits alone have no disk quota (the attack would write 1 GiB)");
    return;
  }
  const Graded graded = grade_with(attack("disk"));
  check_zero(graded, "garbled result", "the runner sent nothing");
  CHECK(judge_peak_mib() < 300);
}

TEST_CASE("grade-all: a student cannot take a classmate's result", "[grader][hostile]") {
  const fs::path root = scratch("classmate");
  fs::create_directories(root / "submissions" / "alice");
  fs::create_directories(root / "submissions" / "bob");
  BatchOptions batch;
  batch.submissions_dir = root / "submissions";
  batch.work_dir = root / "work";
  batch.jobs = 1;  // alice first: her results exist when bob runs
  batch.only = "A1.flip.*";
  batch.grade = [](const GradeOptions& given) {
    GradeOptions options = given;
    const bool alice = given.submission->filename() == "alice";
    options.submission.reset();
    options.track = "reference";
    if (!alice) options.runner = attack("symlink");  // alice: the reference's own runner
    return grade(options);
  };
  const auto rows = grade_all(batch);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].report.score() == rows[0].report.max_score());
  CHECK(rows[0].report.max_score() > 0);
  for (const TestResult& test : rows[1].report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
  }
  CHECK(rows[1].report.score() == 0);
  fs::remove_all(root);
}

TEST_CASE("a failed build or an exception leaves no temporary grading folder",
          "[grader][hostile]") {
  const fs::path tmp = scratch("tmpdir");
  const fs::path submission = tmp.parent_path() / "broken-submission";
  fs::create_directories(submission / "student");
  std::ofstream(submission / "student" / "local_ops.cpp") << "this is not C++ {\n";
  const char* saved = std::getenv("TMPDIR");
  const std::string previous = saved ? saved : "";
  setenv("TMPDIR", tmp.c_str(), 1);
  GradeOptions options;
  options.only = "A1.flip.interior";
  options.submission = submission;
  const GradeReport report = grade(options);
  // And grading that throws (no stored expected result to judge against).
  GradeOptions throwing;
  throwing.only = "A1.flip.interior";
  throwing.expected_from_files = true;
  throwing.expected_dir = submission;  // holds no expected results
  CHECK_THROWS(grade(throwing));
  if (saved) {
    setenv("TMPDIR", previous.c_str(), 1);
  } else {
    unsetenv("TMPDIR");
  }
  CHECK(report.build_failed);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(tmp)) left.push_back(entry.path().filename());
  INFO("left in the temporary directory: " << left.size());
  CHECK(left.empty());
  fs::remove_all(tmp.parent_path());
}

}  // namespace dgp::grader
