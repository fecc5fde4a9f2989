// The reference's side of the subdivision benchmark (bench/subdivision_run.sh), one
// measurement per process so that its peak memory means something:
//   dgp_bench_subdivision_ours loop|catmull_clark FILE [--journal]
// reads FILE, runs one level of the reference's scheme through Ops (unchecked; no journal
// unless --journal) and prints one JSON line: the scheme's wall time alone, the process's
// peak resident memory before and after it, and the face counts. Exit 1 on failure.
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <sys/resource.h>

#include "assignment/ops.h"
#include "assignment/track.h"
#include "journal/journal.h"
#include "mesh/io.h"

namespace {

long peak_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

double cpu_seconds() {  // user + system time of this process
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);  // KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scheme = argc > 1 ? argv[1] : "";
  const bool journaled = argc == 4 && std::string(argv[3]) == "--journal";
  if ((argc != 3 && !journaled) || (scheme != "loop" && scheme != "catmull_clark")) {
    std::cerr << "usage: dgp_bench_subdivision_ours loop|catmull_clark FILE [--journal]\n";
    return 2;
  }
  try {
    dgp::Mesh mesh = dgp::read_mesh(argv[2]).mesh;
    const std::size_t faces_in = mesh.n_faces();
    const long baseline = peak_kib();
    const double cpu_start = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    std::optional<dgp::Journal> journal;
    if (journaled) journal.emplace(mesh);
    dgp::OpsOptions options;
    options.track = &dgp::reference_track();
    options.journal = journal ? &*journal : nullptr;
    std::size_t operations = 0;
    {
      dgp::Ops ops(mesh, options);
      if (scheme == "loop")
        dgp::reference_track().loop_subdivide(ops, dgp::LoopOptions{});
      else
        dgp::reference_track().catmull_clark_subdivide(ops, dgp::CatmullClarkOptions{});
      operations = ops.operations();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "{\"seconds\": " << seconds << ", \"cpu_seconds\": " << cpu_seconds() - cpu_start
              << ", \"baseline_kib\": " << baseline << ", \"peak_kib\": " << peak_kib()
              << ", \"faces_in\": " << faces_in << ", \"faces_out\": " << mesh.n_faces()
              << ", \"operations\": " << operations << "}\n";
  } catch (const std::exception& e) {
    std::cerr << "dgp_bench_subdivision_ours: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
