// Gradescope's results.json (the autograder specification's format).
#include <sstream>

#include <nlohmann/json.hpp>

#include "grader/report.h"
#include "grader/report_detail.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

// The student sees the short reason first, then the full feedback, unless the feedback
// already starts with it.
std::string test_output(const TestResult& test) {
  if (test.output.empty()) return test.reason;
  if (test.reason.empty() || test.output.rfind(test.reason, 0) == 0) return test.output;
  return test.reason + "\n\n" + test.output;
}

json test_json(const TestResult& test) {
  return {{"name", test.title.empty() ? test.id : test.title},
          {"number", test.id},
          {"score", test.score},
          {"max_score", test.max_score},
          {"status", test.passed ? "passed" : "failed"},
          {"output", test_output(test)},
          {"visibility", to_string(test.visibility)}};
}

// The top-level text shown above the tests: the build failure, then any warnings.
std::string summary_output(const GradeReport& report) {
  std::ostringstream out;
  if (report.build_failed)
    out << "The submission was not graded: every test scores 0.\n\n" << report.build_output << '\n';
  for (const std::string& warning : report.warnings) out << "warning: " << warning << '\n';
  out << "Total: " << format_points(report.score()) << "/" << format_points(report.max_score())
      << '\n';
  return out.str();
}

}  // namespace

void write_results_json(const GradeReport& report, const std::filesystem::path& path) {
  json tests = json::array();
  for (const TestResult& test : report.tests) tests.push_back(test_json(test));
  const json results = {{"score", report.score()},
                        {"execution_time", report.seconds},
                        {"output", summary_output(report)},
                        {"output_format", "text"},
                        {"tests", std::move(tests)},
                        {"extra_data",
                         {{"submission", report.submission},
                          {"track", report.track},
                          {"max_score", report.max_score()},
                          {"build_failed", report.build_failed}}}};
  // Student output may hold any bytes: invalid UTF-8 becomes U+FFFD rather than an error.
  const std::string text = results.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  detail::write_file_atomically(path, text);
}

}  // namespace dgp::grader
