// The terminal table and the per-assignment totals every format shares.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "grader/report.h"
#include "mesh/text.h"

namespace dgp::grader {
namespace {

constexpr const char* kGreen = "\033[32m";
constexpr const char* kYellow = "\033[33m";
constexpr const char* kRed = "\033[31m";
constexpr const char* kBold = "\033[1m";
constexpr const char* kReset = "\033[0m";

// Adds ANSI colour around `text` only when asked, so piped output stays plain.
struct Painter {
  bool colour;
  std::string operator()(const std::string& text, const char* code) const {
    return colour ? code + text + kReset : text;
  }
};

const char* colour_of(double score, double max_score, bool passed) {
  if (passed) return kGreen;
  return score > 0 && score < max_score ? kYellow : kRed;
}

std::string fraction(double score, double max_score) {
  return format_points(score) + "/" + format_points(max_score);
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

// Rows are "  ID  POINTS  RESULT"; the id column fits the longest name shown.
struct Layout {
  std::size_t id_width = 4;
  std::size_t points_width = 6;
};

Layout layout_of(const GradeReport& report, const std::vector<AssignmentTotal>& totals) {
  Layout layout;
  for (const TestResult& test : report.tests) {
    const std::size_t hidden =
        test.visibility == Visibility::Visible ? 0 : 3 + std::strlen(to_string(test.visibility));
    layout.id_width = std::max(layout.id_width, test.id.size() + hidden);
    layout.points_width =
        std::max(layout.points_width, fraction(test.score, test.max_score).size());
  }
  for (const AssignmentTotal& total : totals) {
    layout.id_width = std::max(layout.id_width, total.assignment.size() + 6);
    layout.points_width =
        std::max(layout.points_width, fraction(total.score, total.max_score).size());
  }
  layout.points_width =
      std::max(layout.points_width, fraction(report.score(), report.max_score()).size());
  return layout;
}

void print_rows(const GradeReport& report, const Layout& layout, const Painter& paint,
                std::ostream& out) {
  out << "  " << padded("TEST", layout.id_width) << "  " << padded("POINTS", layout.points_width)
      << "  RESULT\n";
  for (const TestResult& test : report.tests) {
    std::string name = test.id;
    if (test.visibility != Visibility::Visible)
      name += std::string(" (") + to_string(test.visibility) + ")";
    const std::string reason =
        test.reason.empty() ? (test.passed ? "passed" : "failed") : test.reason;
    out << "  " << padded(name, layout.id_width) << "  "
        << padded(fraction(test.score, test.max_score), layout.points_width) << "  "
        << paint(terminal_safe(reason), colour_of(test.score, test.max_score, test.passed)) << '\n';
  }
}

void print_totals(const GradeReport& report, const std::vector<AssignmentTotal>& totals,
                  const Layout& layout, const Painter& paint, std::ostream& out) {
  for (const AssignmentTotal& total : totals) {
    const bool all = total.passed == total.tests;
    out << "  " << padded(total.assignment + " total", layout.id_width) << "  "
        << padded(fraction(total.score, total.max_score), layout.points_width) << "  "
        << paint(std::to_string(total.passed) + " of " + std::to_string(total.tests) +
                     " tests passed",
                 colour_of(total.score, total.max_score, all))
        << '\n';
  }
  const double max_score = report.max_score();
  std::ostringstream percent;
  percent << std::fixed << std::setprecision(1)
          << (max_score > 0 ? 100 * report.score() / max_score : 0.0) << "%";
  out << "  " << paint(padded("Total", layout.id_width), kBold) << "  "
      << paint(padded(fraction(report.score(), max_score), layout.points_width), kBold) << "  "
      << percent.str() << '\n';
}

}  // namespace

std::string format_points(double points) {
  if (!std::isfinite(points)) return "?";
  std::ostringstream text;
  text << std::setprecision(2) << std::fixed << points;
  std::string s = text.str();  // "1.50": drop trailing zeros and a bare point
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::vector<AssignmentTotal> assignment_totals(const GradeReport& report) {
  std::vector<AssignmentTotal> totals;
  for (const TestResult& test : report.tests) {
    auto it = std::find_if(totals.begin(), totals.end(), [&](const AssignmentTotal& t) {
      return t.assignment == test.assignment;
    });
    if (it == totals.end()) it = totals.insert(totals.end(), AssignmentTotal{test.assignment});
    it->score += test.score;
    it->max_score += test.max_score;
    it->tests += 1;
    it->passed += test.passed ? 1 : 0;
    it->seconds += test.seconds;
  }
  return totals;
}

void print_table(const GradeReport& report, std::ostream& out, bool colour) {
  const Painter paint{colour};
  const std::vector<AssignmentTotal> totals = assignment_totals(report);
  const Layout layout = layout_of(report, totals);
  out << paint("Grading " + terminal_safe(report.submission) + " (track " +
                   terminal_safe(report.track) + ")",
               kBold)
      << '\n';
  if (report.build_failed) {
    out << paint("The submission was not graded:", kRed) << '\n';
    out << terminal_safe_block(report.build_output, "  | ");
  }
  print_rows(report, layout, paint, out);
  print_totals(report, totals, layout, paint, out);
  for (const std::string& warning : report.warnings)
    out << paint("warning: ", kYellow) << terminal_safe(warning) << '\n';
}

}  // namespace dgp::grader
