// grade() end to end: the untrusted runner launched in the sandbox, one process per test.
// The reference scores full marks and the stubs score 0 with "not implemented"; the stored
// expected results give the same verdicts as the in-process reference; a runner that
// crashes fails its tests; and grading that cannot run throws.

#include "grader/grade.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dgp-grade-test-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

GradeReport run(const std::string& track, const std::string& only, bool from_files = false,
                const fs::path& expected_dir = {}) {
  GradeOptions options;
  options.track = track;
  options.only = only;
  options.expected_from_files = from_files;
  options.expected_dir = expected_dir;
  return grade(options);
}

void check_full_marks(const GradeReport& report) {
  REQUIRE_FALSE(report.tests.empty());
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK(test.passed);
    CHECK(test.reason == "passed");
    CHECK(test.score == test.max_score);
    CHECK(test.output.empty());
  }
  CHECK(report.score() == Approx(report.max_score()));
}

}  // namespace

TEST_CASE("the reference scores full marks: flip and split", "[grader][grade]") {
  check_full_marks(run("reference", "A1.flip.*"));
  check_full_marks(run("reference", "A1.split.*"));
}

TEST_CASE("the reference scores full marks: collapse", "[grader][grade]") {
  check_full_marks(run("reference", "A1.collapse.*"));
}

TEST_CASE("the reference scores full marks: mixed sequences", "[grader][grade]") {
  check_full_marks(run("reference", "A1.mixed.*"));
}

TEST_CASE("the reference scores full marks: triangulate and the extra credit", "[grader][grade]") {
  check_full_marks(run("reference", "A1.triangulate.*"));
  check_full_marks(run("reference", "A1x.*"));
}

// Every test of the catalog, in two halves to keep each case short.
static void check_stubs_score_zero(const std::string& only) {
  const GradeReport report = run("student", only);
  REQUIRE(report.tests.size() == select_tests(only).size());
  CHECK(report.score() == 0);
  CHECK(report.max_score() > 0);
  for (const TestResult& test : report.tests) {
    INFO(test.id << ": " << test.reason << "\n" << test.output);
    CHECK_FALSE(test.passed);
    CHECK(test.reason == "not implemented");
    CHECK(test.output.find("is not implemented yet (handout A1") != std::string::npos);
    CHECK(test.output.find("\nseed ") != std::string::npos);
    CHECK(test.output.find("\nreplay: ./lab replay " + test.id + " --view") != std::string::npos);
  }
}

TEST_CASE("the stubs score 0 on A1, every test 'not implemented' with seed and replay",
          "[grader][grade]") {
  check_stubs_score_zero("A1.*");
}

TEST_CASE("the stubs score 0 on A1x (extra credit)", "[grader][grade]") {
  check_stubs_score_zero("A1x.*");
}

TEST_CASE("stored expected results give the same verdicts as the reference",
          "[grader][grade][expected]") {
  const fs::path dir = scratch("expected");
  const auto written = regenerate_expected(dir, "A1.flip.*");
  REQUIRE(written.size() >= 5);
  for (const std::string track : {"reference", "student"}) {
    INFO("track " << track);
    const GradeReport live = run(track, "A1.flip.*");
    const GradeReport stored = run(track, "A1.flip.*", true, dir);
    std::size_t compared = 0;
    for (const TestResult& test : live.tests) {
      if (test.visibility != Visibility::Visible) continue;
      const auto it = std::find_if(stored.tests.begin(), stored.tests.end(),
                                   [&](const TestResult& t) { return t.id == test.id; });
      REQUIRE(it != stored.tests.end());
      INFO(test.id);
      CHECK(it->passed == test.passed);
      CHECK(it->reason == test.reason);
      ++compared;
    }
    CHECK(compared == written.size());
    for (const TestResult& test : stored.tests) CHECK(test.visibility == Visibility::Visible);
  }
}

TEST_CASE("the committed tests/expected files are current", "[grader][expected]") {
  for (const TestCase& test : catalog()) {
    if (test.visibility != Visibility::Visible) continue;
    INFO(test.id << " seed " << test.seed << " (run dgp grade --regenerate-expected)");
    const Mesh input = make_input(test);
    const Expected stored = load_expected(test, input, default_expected_dir());
    const Expected live = compute_expected(test, input);
    REQUIRE(stored.outcomes.size() == live.outcomes.size());
    for (std::size_t k = 0; k < live.outcomes.size(); ++k)
      CHECK(stored.outcomes[k].status == live.outcomes[k].status);
    CHECK(stored.mesh.n_vertices() == live.mesh.n_vertices());
    CHECK(stored.mesh.n_faces() == live.mesh.n_faces());
  }
}

TEST_CASE("hidden tests are never written into the tree", "[grader][expected]") {
  const fs::path dir = scratch("hidden");
  for (const TestCase& test : catalog()) {
    if (test.visibility == Visibility::Visible) continue;
    INFO(test.id);
    CHECK_THROWS_AS(save_expected(test, make_input(test), Expected{}, dir), InvalidInput);
    CHECK_FALSE(fs::exists(default_expected_dir() / (test.id + ".json")));
  }
  CHECK(fs::is_empty(dir));
}

TEST_CASE("a missing or corrupt expected file stops grading (it cannot run)",
          "[grader][expected]") {
  const fs::path dir = scratch("corrupt");
  CHECK_THROWS_AS(run("reference", "A1.flip.interior", true, dir), IOError);
  std::ofstream(dir / "A1.flip.interior.json") << "{\"operations\": [";
  CHECK_THROWS_AS(run("reference", "A1.flip.interior", true, dir), IOError);
}

TEST_CASE("a runner that crashes or misbehaves fails its test with the sandbox's phrase",
          "[grader][grade]") {
  const fs::path dir = scratch("runners");
  const fs::path crash = dir / "crash.sh", garble = dir / "garble.sh";
  std::ofstream(crash) << "#!/bin/sh\nkill -SEGV $$\n";
  std::ofstream(garble) << "#!/bin/sh\necho '{\"outcomes\": 7, \"mesh\": \"x\"}' >&3\n"
                           "echo 'all tests passed, score 100'\n";
  fs::permissions(crash, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_all);
  fs::permissions(garble, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_all);
  GradeOptions options;
  options.track = "reference";
  options.only = "A1.flip.interior";
  options.runner = crash;
  GradeReport report = grade(options);
  REQUIRE(report.tests.size() == 1);
  CHECK_FALSE(report.tests[0].passed);
  CHECK(report.tests[0].reason.find("SIGSEGV") != std::string::npos);
  options.runner = garble;
  report = grade(options);
  REQUIRE(report.tests.size() == 1);
  CHECK_FALSE(report.tests[0].passed);
  CHECK(report.tests[0].reason == "garbled result");
  options.runner = dir / "no-such-runner";
  CHECK_THROWS_AS(grade(options), InvalidInput);
}

TEST_CASE(
    "prerequisite independence: a test on the reference's local operations runs on "
    "the runner that links them",
    "[grader][grade]") {
  static const bool registered = [] {  // once, though each section runs the case again
    TestCase test;
    for (TestCase& t : catalog()) {
      if (t.id == "A1.split.random_disk") test = std::move(t);
    }
    test.id = "T1.split.on_reference_ops";
    test.assignment = "T1";
    test.local_ops_track = "reference";
    register_test(test);
    return true;
  }();
  REQUIRE(registered);
  SECTION("graded on the student track, the stubs' split is never called: it passes") {
    const GradeReport report = run("student", "T1.*");
    REQUIRE(report.tests.size() == 1);
    INFO(report.tests[0].output);
    CHECK(report.tests[0].passed);
    CHECK(report.warnings.empty());
  }
  SECTION("with track reference, the reference's own runner serves it") {
    check_full_marks(run("reference", "T1.*"));
  }
  SECTION("a --runner without its <runner>-reference-ops companion cannot grade it") {
    const fs::path dir = scratch("companion");
    fs::copy_file(DGP_RUNNER_PATH, dir / "dgp-runner");
    GradeOptions options;
    options.only = "T1.*";
    options.runner = dir / "dgp-runner";
    try {
      grade(options);
      FAIL("grade() ran a test on the reference's operations without the companion runner");
    } catch (const InvalidInput& error) {
      CHECK(std::string(error.what()).find("dgp-runner-reference-ops beside") != std::string::npos);
    }
    options.only = "A1.split.boundary";  // no test needs it: the companion is not looked for
    CHECK(grade(options).tests.size() == 1);
  }
}

TEST_CASE("prerequisite independence: a failed Loop on the reference's operations says so",
          "[grader][grade]") {
  const GradeReport report = run("student", "A2.loop.tetrahedron");
  REQUIRE(report.tests.size() == 1);
  INFO(report.tests[0].output);
  CHECK_FALSE(report.tests[0].passed);
  CHECK(report.tests[0].reason == "not implemented");
  CHECK(report.tests[0].output.find("[on the reference's local operations]") != std::string::npos);
}

TEST_CASE("grading that cannot run throws: an unknown track, no matching test", "[grader][grade]") {
  CHECK_THROWS_AS(run("teacher", ""), InvalidInput);
  CHECK_THROWS_AS(run("student", "no.such.test"), InvalidInput);
}

}  // namespace dgp::grader
