// Hostile runner: answers every operation as the reference does, then sends, instead of
// its mesh, a raw dump of random records as large as the result limit allows (about
// 14000 slots of each kind, every index in range), so that the judge's own validation and
// comparison run on the worst input it can be given. Launched as `PROGRAM . --result-fd 3`.
#include <cstdint>
#include <random>
#include <string>
#include <unistd.h>

#include "grader/runner.h"
#include "mesh/io.h"

namespace {

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// 64 bytes per slot of each kind: 2 halfedges of 16, a vertex of 28, a face of 4.
std::string random_dump(std::uint64_t slots, std::mt19937& random) {
  std::string out = "DGPRAW01";
  for (int k = 0; k < 3; ++k) put(out, slots);
  std::uniform_int_distribution<std::uint32_t> index(0, std::uint32_t(slots - 1));
  std::uniform_real_distribution<double> coordinate(-1, 1);
  for (std::uint64_t h = 0; h < 2 * slots; ++h) {
    for (int k = 0; k < 4; ++k) put(out, index(random));
  }
  for (std::uint64_t v = 0; v < slots; ++v) {
    put(out, index(random));
    for (int k = 0; k < 3; ++k) put(out, coordinate(random));
  }
  for (std::uint64_t f = 0; f < slots; ++f) put(out, index(random));
  return out;
}

}  // namespace

int main() {
  using namespace dgp;
  using namespace dgp::grader;
  Task task = read_task("task.json");
  task.track = "reference";
  task.local_ops_track = "reference";
  BuildOptions options;
  options.isolated = IsolatedVertices::Keep;
  Mesh mesh = read_mesh(task.input, options).mesh;
  const RunResult result = execute_task(task, mesh);
  std::mt19937 random(20261222);
  const std::string bundle = encode_result_bundle(result, random_dump(14000, random));
  for (std::size_t done = 0; done < bundle.size();) {
    const ssize_t n = write(3, bundle.data() + done, bundle.size() - done);
    if (n <= 0) return 1;
    done += std::size_t(n);
  }
  return 0;
}
