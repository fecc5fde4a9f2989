#include "grader/catalog.h"

#include <algorithm>
#include <mutex>
#include <set>

#include "grader/parts/parts.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<TestCase>& registered() {
  static std::vector<TestCase> tests;
  return tests;
}

}  // namespace

const char* to_string(TestKind kind) {
  switch (kind) {
    case TestKind::Easy: return "easy";
    case TestKind::Boundary: return "boundary";
    case TestKind::Refusal: return "refusal";
    case TestKind::Random: return "random";
  }
  return "?";
}

bool has_hidden_tests() {
#ifdef DGP_HAVE_HIDDEN_TESTS
  return true;
#else
  return false;
#endif
}

bool is_released(std::string_view assignment, std::string_view released) {
  if (released.empty()) return true;
  for (std::size_t begin = 0; begin <= released.size();) {
    const std::size_t end = std::min(released.find(',', begin), released.size());
    const std::string_view name = released.substr(begin, end - begin);
    if (assignment == name ||
        (assignment.size() == name.size() + 1 && assignment.substr(0, name.size()) == name &&
         assignment.back() == 'x')) {
      return true;
    }
    begin = end + 1;
  }
  return false;
}

std::vector<TestCase> catalog() {
  std::vector<TestCase> tests;
#ifdef DGP_HAVE_HIDDEN_TESTS
#define DGP_ADD_PART_TESTS(P) add_##P##_tests(tests), add_##P##_hidden_tests(tests);
#else
#define DGP_ADD_PART_TESTS(P) add_##P##_tests(tests);
#endif
  DGP_GRADER_PARTS(DGP_ADD_PART_TESTS)
#undef DGP_ADD_PART_TESTS
#ifdef DGP_RELEASED_ASSIGNMENTS
  std::erase_if(tests, [](const TestCase& test) {
    return !is_released(test.assignment, DGP_RELEASED_ASSIGNMENTS);
  });
#endif
  {
    const std::lock_guard lock(registry_mutex());
    tests.insert(tests.end(), registered().begin(), registered().end());
  }
  std::set<std::string> ids;
  for (const TestCase& test : tests) {
    if (!ids.insert(test.id).second) throw InvalidInput("catalog: duplicate test id " + test.id);
  }
  return tests;
}

void register_test(TestCase test) {
  const std::lock_guard lock(registry_mutex());
  registered().push_back(std::move(test));
}

bool glob_match(std::string_view pattern, std::string_view text) {
  // Iterative matcher with one backtrack point: linear in practice, never exponential.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p, ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = t;
    } else if (star != std::string_view::npos) {
      p = star + 1, t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<TestCase> select_tests(std::string_view pattern) {
  std::vector<TestCase> selected;
  for (TestCase& test : catalog()) {
    if (pattern.empty() || glob_match(pattern, test.id)) selected.push_back(std::move(test));
  }
  return selected;
}

std::vector<AssignmentPoints> points_per_assignment(const std::vector<TestCase>& tests) {
  std::vector<AssignmentPoints> totals;
  for (const TestCase& test : tests) {
    auto it = std::find_if(totals.begin(), totals.end(), [&](const AssignmentPoints& a) {
      return a.assignment == test.assignment;
    });
    if (it == totals.end()) {
      totals.push_back(
          {test.assignment, 0, 0, !test.assignment.empty() && test.assignment.back() == 'x'});
      it = totals.end() - 1;
    }
    it->points += test.points;
    ++it->tests;
  }
  return totals;
}

}  // namespace dgp::grader
