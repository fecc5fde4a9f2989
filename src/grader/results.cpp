#include "grader/results.h"

namespace dgp::grader {

const char* to_string(Visibility visibility) {
  switch (visibility) {
    case Visibility::Visible: return "visible";
    case Visibility::Hidden: return "hidden";
    case Visibility::AfterDueDate: return "after_due_date";
  }
  return "visible";
}

double GradeReport::score() const {
  double total = 0;
  for (const TestResult& test : tests) total += test.score;
  return total;
}

double GradeReport::max_score() const {
  double total = 0;
  for (const TestResult& test : tests) total += test.max_score;
  return total;
}

}  // namespace dgp::grader
