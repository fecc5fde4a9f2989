#include "grader/grade.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "grader/catalog.h"
#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/launch.h"
#include "grader/part.h"
#include "mesh/errors.h"
#include "mesh/io.h"
#ifdef DGP_HAVE_SANDBOX
#include "grader/submission.h"
#endif

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kShownOutputLines = 5;

struct Setup {
  fs::path runner;
  // The runner's companion on the reference's local operations (<runner>-reference-ops),
  // for the tests graded on them (uses_reference_ops); empty when none is used.
  fs::path reference_ops_runner;
  fs::path work;
  bool from_files = false;
  fs::path expected_dir;
  std::string track;
};

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The last few lines the runner printed: a hint for the student, never a verdict.
std::string output_tail(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) lines.push_back(line.substr(0, 300));
  if (lines.empty()) return "";
  std::string tail = "\nyour runner's last output lines:";
  for (std::size_t k = lines.size() > kShownOutputLines ? lines.size() - kShownOutputLines : 0;
       k < lines.size(); ++k)
    tail += "\n  | " + lines[k];
  return tail;
}

// Launches the runner on a prepared folder and decodes the bundle it sent, or says why
// there is nothing to judge (the runner failed, or its result is refused).
std::optional<Verdict> receive(const TestCase& test, const fs::path& runner, const fs::path& folder,
                               const Mesh& input, std::size_t items, ResultBundle& bundle,
                               double* cpu_seconds) {
  const std::size_t limit = result_bundle_limit(input, items);
  const Launch launch = launch_runner(runner, folder, test.timeout_seconds, limit);
  if (cpu_seconds) *cpu_seconds = launch.cpu_seconds;
  if (launch.result_too_large) {
    return Verdict{false, "result too large",
                   "the runner's result is larger than the " + std::to_string(limit >> 10) +
                       " KiB a correct one can need for this test; it was not read"};
  }
  if (!launch.exited_cleanly) {
    return Verdict{false, launch.describe,
                   "the runner " + launch.describe + output_tail(launch.output)};
  }
  try {
    bundle = decode_result_bundle(launch.result);
  } catch (const IOError& error) {
    return Verdict{false, "garbled result",
                   std::string("the runner's result cannot be read: ") + error.what()};
  }
  return std::nullopt;
}

// A student's algorithm graded on the reference's local operations (prerequisite
// independence) runs on the companion runner; with track reference the reference's own
// runner has them all.
bool uses_reference_ops(const TestCase& test, const std::string& track) {
  return test.local_ops_track == "reference" && track == "student";
}

TestResult grade_one(const TestCase& test, const Setup& setup, const fs::path& folder) {
  const auto start = Clock::now();
  const fs::path& runner =
      uses_reference_ops(test, setup.track) ? setup.reference_ops_runner : setup.runner;
  TestResult result{
      test.id, test.assignment, test.title, test.visibility, 0, test.points, false, "", "", 0};
  fs::create_directories(folder);
  write_mesh(make_input(test), (folder / "input.obj").string());
  const Mesh input = read_mesh((folder / "input.obj").string()).mesh;  // what the runner reads
  PartContext context{folder,
                      runner,
                      setup.track,
                      setup.from_files,
                      setup.expected_dir,
                      [&](std::size_t items, ResultBundle& bundle, double* cpu_seconds) {
                        return receive(test, runner, folder, input, items, bundle, cpu_seconds);
                      }};
  const Verdict verdict = part_grader(test.part).grade(test, input, context);
  result.passed = verdict.passed;
  result.score = verdict.passed ? test.points : 0;
  result.reason = verdict.passed ? "passed" : verdict.reason;
  if (!verdict.passed) {
    result.output =
        verdict.details +
        (uses_reference_ops(test, setup.track) ? "\n[on the reference's local operations]" : "") +
        "\nseed " + std::to_string(test.seed) + "\nreplay: ./lab replay " + test.id + " --view";
  }
  result.seconds = since(start);
  return result;
}

// The grading's scratch folder: the one asked for, or a fresh temporary one that is removed
// on every way out (a failed build, an exception) by the destructor.
class WorkDir {
 public:
  explicit WorkDir(const GradeOptions& options) {
    if (!options.work_dir.empty()) {
      std::error_code error;
      fs::create_directories(options.work_dir, error);
      if (error || !fs::is_directory(options.work_dir))
        throw IOError(options.work_dir.string(), "", "cannot create the work folder");
      path_ = fs::absolute(options.work_dir);
      return;
    }
    std::string pattern = (fs::temp_directory_path() / "dgp-grade-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw IOError(pattern, "", "cannot create a temporary work folder");
    path_ = pattern;
    temporary_ = true;
  }
  ~WorkDir() {
    std::error_code ignored;
    if (temporary_) fs::remove_all(path_, ignored);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool temporary_ = false;
};

// Grades `tests` with a small pool of threads; results keep catalog order.
void grade_all(const std::vector<TestCase>& tests, const Setup& setup, const GradeOptions& options,
               GradeReport& report) {
  report.tests.resize(tests.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t i; (i = next++) < tests.size();) {
      try {
        TestResult result = grade_one(tests[i], setup, setup.work / tests[i].id);
        const std::lock_guard lock(mutex);
        report.tests[i] = std::move(result);
        if (options.on_test) options.on_test(report.tests[i], ++done, tests.size());
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = tests.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < std::max<std::size_t>(1, options.threads) && k < tests.size(); ++k)
    pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<TestCase> chosen_tests(const GradeOptions& options, bool from_files) {
  std::vector<TestCase> tests = select_tests(options.only);
  if (from_files)
    std::erase_if(tests, [](const TestCase& t) { return t.visibility != Visibility::Visible; });
  if (tests.empty()) throw InvalidInput("grade: no test matches '" + options.only + "'");
  return tests;
}

// A report whose submission failed to build: every test at 0, with the build's message.
void mark_build_failed(GradeReport& report, const std::vector<TestCase>& tests,
                       const std::string& step, const std::string& message) {
  report.build_failed = true;
  report.build_output = message;
  report.tests.push_back({"build.compiles", "build",
                          "the submission compiles, links and passes the symbol check",
                          Visibility::Visible, 0, 0, false, step + " failed", message, 0});
  for (const TestCase& test : tests) {
    report.tests.push_back({test.id, test.assignment, test.title, test.visibility, 0, test.points,
                            false, "did not compile",
                            "the submission did not build (" + step + "); see the build output",
                            0});
  }
}

// The student's runner links no reference (core.cmake); the reference has its own.
fs::path default_runner(const std::string& track) {
#ifdef DGP_REFERENCE_RUNNER_PATH
  if (track == "reference") return DGP_REFERENCE_RUNNER_PATH;
#endif
  if (track == "reference") throw InvalidInput("grade: this build has no reference runner");
  return DGP_RUNNER_PATH;
}

// Where the tests on the reference's local operations run. This build links them (core.cmake
// dgp-runner-reference-ops): beside `runner`, which must exist. The student release has
// none: those tests then run on the student's own operations, said in one warning.
void place_reference_ops_tests(std::vector<TestCase>& tests, Setup& setup,
                               [[maybe_unused]] const fs::path& companion,
                               [[maybe_unused]] GradeReport& report) {
  std::size_t count = 0;
  for (const TestCase& test : tests) count += uses_reference_ops(test, setup.track);
  if (count == 0) return;
  const std::string tests_text = std::to_string(count) + (count == 1 ? " test" : " tests");
#ifdef DGP_HAVE_REFERENCE_OPS_RUNNER
  if (companion.empty() || !fs::exists(companion))
    throw InvalidInput(
        "grade: " + tests_text + (count == 1 ? " runs" : " run") +
        " on the reference's local operations, which needs the runner " +
        (companion.empty() ? setup.runner.string() + "-reference-ops" : companion.string()) +
        " beside " + setup.runner.string() + "; it does not exist");
  setup.reference_ops_runner = companion;
#else
  for (TestCase& test : tests)
    if (uses_reference_ops(test, setup.track)) test.local_ops_track = "";
  report.warnings.push_back(
      tests_text + (count == 1 ? " uses" : " use") +
      " the reference's local operations at grading time (so that a mistake in "
      "your A1 operations costs A1's points only); this tree has no reference, so here they ran "
      "on your own local operations");
#endif
}

}  // namespace

GradeReport grade(const GradeOptions& options) {
  const auto start = Clock::now();
  if (options.track != "student" && options.track != "reference")
    throw InvalidInput("grade: unknown track '" + options.track + "' (student or reference)");
  if (options.track == "reference" && !reference_available() && !options.runner)
    throw InvalidInput("grade: this build has no reference track");
  Setup setup;
  setup.track = options.track;
  setup.from_files = options.expected_from_files || !reference_available();
  setup.expected_dir = options.expected_dir.empty() ? default_expected_dir() : options.expected_dir;
  std::vector<TestCase> tests = chosen_tests(options, setup.from_files);
  GradeReport report;
  report.track = options.track;
  report.submission = options.submission ? options.submission->filename().string() : "working tree";
  if (std::string warning = launch_warning(); !warning.empty()) report.warnings.push_back(warning);
  const WorkDir work(options);
  setup.work = work.path();
  setup.runner = options.runner ? fs::absolute(*options.runner) : default_runner(options.track);
  fs::path companion = setup.runner.string() + "-reference-ops";
  if (options.submission) {
#ifdef DGP_HAVE_SANDBOX
    const SubmissionBuild build = build_submission(*options.submission, setup.work / "submission");
    if (!build.ok) {
      mark_build_failed(report, tests, build.failed_step, build.message);
      report.seconds = since(start);
      return report;
    }
    setup.runner = build.runner;
    companion = build.reference_ops_runner;
#else
    throw InvalidInput("grade: --submission needs the sandbox, which this build lacks");
#endif
  }
  place_reference_ops_tests(tests, setup, companion, report);
  grade_all(tests, setup, options, report);
  report.seconds = since(start);
  return report;
}

}  // namespace dgp::grader
