#include "release/student_check.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grader/catalog.h"
#include "mesh/errors.h"
#include "release/internal.h"
#include "release/leaks.h"
#include "release/student_process.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

using detail::read_file;

std::vector<Leak> readme_problems(const fs::path& tree) {
  std::vector<Leak> problems;
  const std::string readme = read_file(tree / "README.md");
  std::string lower = readme;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (const std::size_t at = lower.find("instructor"); at != std::string::npos) {
    problems.push_back({"README.md", "speaks to instructors: \"" + readme.substr(at, 40) + "\""});
  }
  // Every `path` of the tree the README names must be in it.
  for (std::size_t open = readme.find('`'); open != std::string::npos;) {
    const std::size_t close = readme.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string span = readme.substr(open + 1, close - open - 1);
    static const char* const roots[] = {"student/", "handouts/", "src/", "scenes/", "tests/"};
    const bool tree_path = span.find_first_of(" *<") == std::string::npos &&
                           std::any_of(std::begin(roots), std::end(roots),
                                       [&](const char* root) { return span.rfind(root, 0) == 0; });
    if (tree_path && !fs::exists(tree / span)) {
      problems.push_back({"README.md", "names " + span + ", which the release does not have"});
    }
    open = readme.find('`', close + 1);
  }
  return problems;
}

// The stubs' results: every test at 0 "not implemented", none crashed or timed out.
std::vector<Leak> stub_results_problems(const fs::path& results_json, const std::string& label) {
  std::vector<Leak> problems;
  const nlohmann::json results = nlohmann::json::parse(read_file(results_json), nullptr, false);
  if (results.is_discarded() || !results.contains("tests") || results["tests"].empty()) {
    return {{label, "wrote no valid results.json with tests"}};
  }
  if (results.value("score", -1.0) != 0) {
    problems.push_back({label, "the stubs scored " + results["score"].dump() + ", not 0"});
  }
  for (const nlohmann::json& test : results["tests"]) {
    const std::string output = test.value("output", "");
    if (output.find("not implemented") == std::string::npos) {
      problems.push_back({label, "test " + test.value("number", "?") +
                                     " did not fail as "
                                     "not implemented: " +
                                     output.substr(0, 160)});
    }
  }
  return problems;
}

// With the others absent, the release's own catalog has only the chosen parts' tests.
std::vector<Leak> absent_parts_graded(const fs::path& results_json, const ReleaseSource& committed,
                                      const StudentReleaseOptions& options) {
  if (options.assignments.empty() || options.others != OthersMode::Absent) return {};
  std::string chosen;
  for (const std::string& name : options.assignments) chosen += (chosen.empty() ? "" : ",") + name;
  std::vector<Leak> problems;
  const nlohmann::json results = nlohmann::json::parse(read_file(results_json), nullptr, false);
  for (const nlohmann::json& graded : results.value("tests", nlohmann::json::array())) {
    const std::string id = graded.value("number", "");
    for (const CatalogTest& test : committed.tests) {
      if (test.id == id && !grader::is_released(test.assignment, chosen)) {
        problems.push_back({"./lab grade", "graded " + id + " of " + test.assignment +
                                               ", a part not released (" +
                                               kReleasedAssignmentsFile + ")"});
      }
    }
  }
  return problems;
}

class CheckLog {
 public:
  explicit CheckLog(std::ostream& log) : log_(log) {}
  void step(const std::string& what, const std::vector<Leak>& problems) {
    log_ << "release check: " << what << ": " << (problems.empty() ? "ok" : "FAILED") << '\n';
    for (const Leak& problem : problems) log_ << "  " << to_string(problem) << '\n';
    failures_ += problems.size();
  }
  std::size_t failures() const { return failures_; }

 private:
  std::ostream& log_;
  std::size_t failures_ = 0;
};

// Runs `./lab ARGS` in the copy; a failure names the log, whose last lines are printed.
std::vector<Leak> run_lab(const fs::path& tree, const std::vector<std::string>& args,
                          const fs::path& log_file) {
  std::vector<std::string> argv = {"./lab"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult lab = run_process(argv, tree, log_file);
  if (lab.exit_code == 0) return {};
  const std::string output = read_file(log_file);
  const std::size_t tail = output.size() > 1500 ? output.size() - 1500 : 0;
  return {{"./lab " + args.front(),
           "exited with " + std::to_string(lab.exit_code) + ":\n" + output.substr(tail)}};
}

}  // namespace

int check_student_release(const ReleaseSource& committed, const StudentReleaseOptions& options,
                          std::ostream& log) {
  ScratchDir scratch("dgp-release-check");
  const fs::path tree = scratch.path() / "tree";
  fs::copy(options.out, tree, fs::copy_options::recursive);
  CheckLog check(log);

  check.step("no file of reference/", find_reference_files(tree, committed.tree));
  check.step("no function body of reference/",
             find_reference_bodies(tree, reference_bodies(committed.tree)));
  std::vector<std::string> hidden;
  for (const CatalogTest& test : committed.tests) {
    if (!test.visible) hidden.push_back(test.id);
  }
  check.step("no hidden test id (" + std::to_string(hidden.size()) + " ids)",
             find_test_ids(tree, hidden));
  check.step("README.md is for students", readme_problems(tree));

  if (options.grader.empty()) throw Error("check_student_release: no dgp to grade the stubs with");
  const fs::path stub_results = scratch.path() / "stubs-results.json";
  const ProcessResult graded = run_process({options.grader.string(), "grade", "--submission",
                                            tree.string(), "--results-json", stub_results.string()},
                                           scratch.path());
  check.step("the stubs grade at 0 (dgp grade --submission)",
             graded.exit_code != 0
                 ? std::vector<Leak>{{"student/", "dgp grade failed: " + graded.output}}
                 : stub_results_problems(stub_results, "student/ (dgp grade --submission)"));

  if (!options.skip_build) {
    const fs::path lab_results = scratch.path() / "lab-results.json";
    std::vector<Leak> lab = run_lab(tree, {"grade", "--results-json", lab_results.string()},
                                    scratch.path() / "lab.log");
    if (lab.empty()) lab = stub_results_problems(lab_results, "./lab grade");
    if (lab.empty()) lab = absent_parts_graded(lab_results, committed, options);
    check.step("configures, builds and grades the stubs at 0, released parts only (./lab)", lab);
    std::size_t objects = 0;
    for (const fs::path& file : release_files(tree / "build")) objects += file.extension() == ".o";
    std::vector<Leak> symbols = find_reference_symbols(tree / "build");
    if (objects == 0) symbols.push_back({"build/", "holds no object to check"});
    check.step("no reference symbol in the " + std::to_string(objects) + " built objects", symbols);
  }
  if (options.full_check) {
    check.step("./lab test passes", run_lab(tree, {"test"}, scratch.path() / "lab-test.log"));
  }
  log << "release check: " << (check.failures() == 0 ? "passed" : "FAILED") << " ("
      << check.failures() << " problems)\n";
  return check.failures() == 0 ? 0 : 1;
}

}  // namespace dgp::release
