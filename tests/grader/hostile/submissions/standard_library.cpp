// Not hostile (appended to the stubs): the standard library an honest student reaches for,
// which the symbol check must accept (intake_test.cpp).
#include <algorithm>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace dgp::student {
// A helper of the student's own (a dgp::student:: definition is allowed).
std::string describe_counts(const std::vector<int>& values) {
  std::unordered_map<int, int> counts;
  for (int v : values) ++counts[v];
  std::map<int, int> sorted(counts.begin(), counts.end());
  std::ostringstream text;
  for (const auto& [value, count] : sorted) text << value << 'x' << std::to_string(count) << ' ';
  std::function<bool(int, int)> less = [](int a, int b) { return a < b; };
  std::vector<int> copy = values;
  std::sort(copy.begin(), copy.end(), less);
  return text.str() + std::to_string(copy.empty() ? 0.0 : copy.front() * 0.5);
}
}  // namespace dgp::student
