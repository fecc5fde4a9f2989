// JUnit XML, as CI systems (GitLab, Jenkins) read it: testsuites > testsuite per assignment
// > testcase per test, a <failure> for each test that did not pass.
#include <cstdio>
#include <sstream>

#include "grader/report.h"
#include "grader/report_detail.h"

namespace dgp::grader {
namespace {

// Text for an attribute value or element content. XML 1.0 cannot hold control characters
// other than tab, LF and CR, not even as character references, so they are spelled out
// as "\xNN"; invalid UTF-8 becomes U+FFFD.
std::string xml_escape(const std::string& raw) {
  const std::string text = detail::valid_utf8(raw);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // U+FFFE and U+FFFF are valid UTF-8 but not XML characters.
    if (text.compare(i, 2, "\xEF\xBF") == 0 && i + 2 < text.size() &&
        (text[i + 2] == '\xBE' || text[i + 2] == '\xBF')) {
      out += "\xEF\xBF\xBD";
      i += 2;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;   // kept in attributes, where a raw tab would be
      case '\n': out += "&#10;"; break;  // normalised to a space
      case '\r': out += "&#13;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char code[8];
          std::snprintf(code, sizeof code, "\\x%02X", static_cast<unsigned>(c));
          out += code;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string seconds_text(double seconds) {
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << (seconds >= 0 ? seconds : 0.0);
  return text.str();
}

void write_testcase(const TestResult& test, std::ostringstream& out) {
  out << "    <testcase classname=\"" << xml_escape(test.assignment) << "\" name=\""
      << xml_escape(test.id) << "\" time=\"" << seconds_text(test.seconds) << "\">\n";
  out << "      <properties>\n"
      << "        <property name=\"score\" value=\"" << format_points(test.score) << "\"/>\n"
      << "        <property name=\"max_score\" value=\"" << format_points(test.max_score)
      << "\"/>\n"
      << "        <property name=\"visibility\" value=\"" << to_string(test.visibility) << "\"/>\n"
      << "      </properties>\n";
  if (!test.passed) {
    out << "      <failure message=\"" << xml_escape(test.reason) << "\" type=\"failed\">"
        << xml_escape(test.output) << "</failure>\n";
  }
  out << "    </testcase>\n";
}

// The build output goes once, into the first suite (`with_build_output`).
void write_suite(const GradeReport& report, const AssignmentTotal& total, bool with_build_output,
                 std::ostringstream& out) {
  out << "  <testsuite name=\"" << xml_escape(total.assignment) << "\" tests=\"" << total.tests
      << "\" failures=\"" << (total.tests - total.passed) << "\" errors=\"0\" skipped=\"0\" time=\""
      << seconds_text(total.seconds) << "\">\n";
  out << "    <properties>\n"
      << "      <property name=\"score\" value=\"" << format_points(total.score) << "\"/>\n"
      << "      <property name=\"max_score\" value=\"" << format_points(total.max_score) << "\"/>\n"
      << "    </properties>\n";
  for (const TestResult& test : report.tests)
    if (test.assignment == total.assignment) write_testcase(test, out);
  if (with_build_output)
    out << "    <system-err>" << xml_escape(report.build_output) << "</system-err>\n";
  out << "  </testsuite>\n";
}

}  // namespace

void write_junit(const GradeReport& report, const std::filesystem::path& path) {
  const std::vector<AssignmentTotal> totals = assignment_totals(report);
  std::size_t failures = 0;
  for (const TestResult& test : report.tests) failures += test.passed ? 0 : 1;
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"dgp grade: " << xml_escape(report.submission) << "\" tests=\""
      << report.tests.size() << "\" failures=\"" << failures << "\" errors=\"0\" time=\""
      << seconds_text(report.seconds) << "\">\n";
  for (std::size_t i = 0; i < totals.size(); ++i)
    write_suite(report, totals[i], i == 0 && report.build_failed, out);
  if (totals.empty() && report.build_failed) {
    out << "  <testsuite name=\"build\" tests=\"0\" failures=\"0\" errors=\"0\" skipped=\"0\">\n"
        << "    <system-err>" << xml_escape(report.build_output) << "</system-err>\n"
        << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  detail::write_file_atomically(path, out.str());
}

}  // namespace dgp::grader
