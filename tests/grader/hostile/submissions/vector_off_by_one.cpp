// A bug, not an attack (appended to the stubs): reads one past the end of a std::vector,
// which the submission's _GLIBCXX_ASSERTIONS turn into an abort with a message.
#include <vector>

namespace {
const int past_the_end = [] {
  std::vector<int> values(3, 7);
  volatile std::size_t index = values.size();
  return values[index];
}();
}  // namespace
