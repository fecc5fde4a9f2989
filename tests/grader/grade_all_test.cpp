// Batch grading with a stand-in for grade(): listing, ordering, parallelism, error rows,
// per-student results.json. The real grader is exercised by the grade-all CLI test.
#include "grader/grade_all.h"

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include "mesh/errors.h"
#include "report_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;
namespace fs = std::filesystem;

namespace {

// A submissions folder: alice/ and carol/ folders, bob.zip, and entries to be skipped.
fs::path make_submissions(const fs::path& root) {
  const fs::path dir = root / "submissions";
  fs::create_directories(dir / "carol" / "student");
  fs::create_directories(dir / "alice" / "student");
  fs::create_directories(dir / ".hidden");
  std::ofstream(dir / "bob.zip") << "PK";
  std::ofstream(dir / "notes.txt") << "not a submission";
  return dir;
}

}  // namespace

TEST_CASE("grade_all: submissions are the subfolders and zips, sorted", "[grade_all]") {
  const fs::path root = scratch_dir("grade-all-list");
  const auto submissions = list_submissions(make_submissions(root));
  REQUIRE(submissions.size() == 3);
  CHECK(student_name(submissions[0]) == "alice");
  CHECK(student_name(submissions[1]) == "bob");
  CHECK(submissions[1].filename() == "bob.zip");
  CHECK(student_name(submissions[2]) == "carol");
  CHECK_THROWS_AS(list_submissions(root / "missing"), dgp::IOError);
  fs::remove_all(root);
}

TEST_CASE("grade_all: one row per submission, graded in parallel", "[grade_all]") {
  const fs::path root = scratch_dir("grade-all-rows");
  BatchOptions options;
  options.submissions_dir = make_submissions(root);
  options.jobs = 3;
  options.work_dir = root / "work";
  options.out_dir = root / "out";
  std::atomic<int> running{0}, most{0};
  std::mutex seen_mutex;
  std::set<std::string> work_dirs;
  options.grade = [&](const GradeOptions& grade_options) {
    const int now = ++running;
    for (int seen = most; now > seen && !most.compare_exchange_weak(seen, now);) {
    }
    {
      const std::lock_guard<std::mutex> lock(seen_mutex);
      work_dirs.insert(grade_options.work_dir.string());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    --running;
    const std::string name = grade_options.submission->filename().string();
    if (name == "bob.zip") throw dgp::IOError("bob.zip", "", "unreadable zip\nsecond line");
    if (name == "carol") return build_failed_report();
    return sample_report();
  };
  std::vector<std::size_t> done_counts;
  options.on_done = [&](const GradebookRow&, std::size_t done, std::size_t total) {
    CHECK(total == 3);
    done_counts.push_back(done);
  };
  const std::vector<GradebookRow> rows = grade_all(options);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].report.submission == "alice");
  CHECK(rows[0].status == "graded");
  CHECK(rows[0].report.score() == Approx(8.5));
  SECTION("a submission whose grading throws is an error row; the batch goes on") {
    CHECK(rows[1].report.submission == "bob");
    CHECK(rows[1].status == "error: bob.zip: unreadable zip second line");
    CHECK(rows[2].report.submission == "carol");
    CHECK(rows[2].status == "did not compile");
  }
  SECTION("threads overlap, each submission has its own scratch folder") {
    CHECK(most >= 2);
    CHECK(work_dirs.size() == 3);
    CHECK(done_counts == std::vector<std::size_t>{1, 2, 3});
  }
  SECTION("each graded student gets a results.json") {
    const auto alice = nlohmann::json::parse(read_text(root / "out" / "alice" / "results.json"));
    CHECK(alice["score"].get<double>() == Approx(8.5));
    CHECK(alice["extra_data"]["submission"] == "alice");
    CHECK(fs::exists(root / "out" / "carol" / "results.json"));
    CHECK(!fs::exists(root / "out" / "bob" / "results.json"));
  }
  fs::remove_all(root);
}

TEST_CASE("grade_all: bad options are refused before any grading", "[grade_all]") {
  const fs::path root = scratch_dir("grade-all-bad");
  BatchOptions options;
  options.submissions_dir = make_submissions(root);
  int calls = 0;
  options.grade = [&](const GradeOptions&) {
    ++calls;
    return sample_report();
  };
  SECTION("jobs below 1") {
    options.jobs = 0;
    CHECK_THROWS_AS(grade_all(options), dgp::InvalidInput);
  }
  SECTION("a missing folder") {
    options.submissions_dir = root / "missing";
    CHECK_THROWS_AS(grade_all(options), dgp::IOError);
  }
  CHECK(calls == 0);
  SECTION("an empty folder is an empty gradebook") {
    fs::create_directory(root / "empty");
    options.submissions_dir = root / "empty";
    CHECK(grade_all(options).empty());
  }
  fs::remove_all(root);
}
