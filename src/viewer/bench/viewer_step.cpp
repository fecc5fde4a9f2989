// The viewer's step benchmark: CPU cost of one timeline step, i.e. the journal seek plus
// the incremental update of the GPU-ready arrays (GeometryCache, dirty ranges collected),
// timed apart from rasterisation. Steps forward then back through every step of a random
// local-operation run on a 100k-face grid, one step at a time.
//
//   dgp-view-bench [--faces-side N] [--steps N]      (Release build for real figures)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "mesh/primitives.h"
#include "viewer/core/geometry_cache.h"
#include "viewer/core/session.h"

using namespace dgp;
using namespace dgp::viewer;
using Clock = std::chrono::steady_clock;

namespace {

struct Figures {
  double mean = 0, median = 0, p99 = 0, p999 = 0, max = 0;  // microseconds
};

Figures summarise(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  Figures f;
  for (double x : us) f.mean += x;
  f.mean /= double(us.size());
  f.median = us[us.size() / 2];
  f.p99 = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  f.p999 = us[std::min(us.size() - 1, us.size() * 999 / 1000)];
  f.max = us.back();
  return f;
}

// CPU time of this thread in microseconds: the machine may be shared, and a preempted
// thread's wall-clock time says nothing about the work a step costs.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e6 + double(t.tv_nsec) / 1e3;
}

// One step of `delta`, then the cache update and the dirty ranges the renderer would
// upload; returns microseconds and adds the bytes to `bytes`.
double timed_step(Session& s, GeometryCache& cache, long delta, std::size_t& bytes) {
  const double start = thread_cpu_us();
  s.step(delta);
  const Changes changes = s.take_changes();
  cache.update(s.mesh(), changes.touched, {});
  const DirtyRanges dirty = cache.take_dirty();
  const double end = thread_cpu_us();
  for (const Range& r : dirty.surface) bytes += (r.end - r.begin) * sizeof(SurfaceVertex);
  for (const Range& r : dirty.lines) bytes += (r.end - r.begin) * sizeof(LineVertex);
  for (const Range& r : dirty.points) bytes += (r.end - r.begin) * sizeof(PointVertex);
  return end - start;
}

long option(int argc, char** argv, const char* name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return std::strtol(argv[i + 1], nullptr, 10);
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const int side = int(option(argc, argv, "--faces-side", 224));  // 2 * 224^2 = 100,352 faces
  const long wanted = option(argc, argv, "--steps", 10000);
  Session s{grid(side, side)};
  std::printf("mesh: grid %d x %d, %zu faces\n", side, side, s.mesh().n_faces());
  const Algorithm& a = algorithm_named("random_local_operations");
  RunRequest r{&a, a.parameters, &reference_track(), false};
  set_parameter(r.parameters, "count", std::to_string(wanted + wanted / 4));
  set_parameter(r.parameters, "per_iteration", "1000000");
  const auto run_start = Clock::now();
  s.start_run(r);
  s.run()->wait(600);
  std::printf("run: %zu steps recorded in %.2f s\n", s.steps(),
              std::chrono::duration<double>(Clock::now() - run_start).count());
  const long steps = std::min<long>(wanted, long(s.steps()));
  GeometryCache cache;
  const auto build_start = Clock::now();
  cache.rebuild(s.mesh(), {});
  cache.take_dirty();
  s.take_changes();
  std::printf("full rebuild of the arrays: %.1f ms (%zu surface vertices)\n",
              std::chrono::duration<double, std::milli>(Clock::now() - build_start).count(),
              cache.surface().size());
  std::size_t bytes = 0;
  std::vector<double> forward, backward;
  for (long i = 0; i < steps; ++i) {
    forward.push_back(timed_step(s, cache, +1, bytes));
    if (forward.back() > 5000)
      std::printf("slow: step %zu %.0f us: %s\n", s.cursor(), forward.back(),
                  s.current()->label.c_str());
  }
  for (long i = 0; i < steps; ++i) backward.push_back(timed_step(s, cache, -1, bytes));
  std::printf("%-9s %8s %8s %8s %8s %8s   (CPU microseconds per step: seek + array update)\n",
              "direction", "mean", "median", "p99", "p99.9", "max");
  for (const auto& [name, us] : {std::pair{"forward", forward}, std::pair{"backward", backward}}) {
    const Figures f = summarise(us);
    std::printf("%-9s %8.1f %8.1f %8.1f %8.1f %8.1f\n", name, f.mean, f.median, f.p99, f.p999,
                f.max);
  }
  std::printf("upload: %.1f bytes per step on average (dirty ranges)\n",
              double(bytes) / double(2 * steps));
  const Figures all = summarise([&] {
    auto v = forward;
    v.insert(v.end(), backward.begin(), backward.end());
    return v;
  }());
  // A step that first allocates past the arrays' capacity (the reader's mesh copy, ours
  // have headroom) pays a one-off reallocation: listed above as "slow", judged by p99.9.
  std::printf("verdict: p99.9 %.3f ms, max %.2f ms per step, budget 5 ms: %s\n", all.p999 / 1000,
              all.max / 1000, all.p999 < 5000 ? "ok" : "OVER");
  return all.p999 < 5000 ? 0 : 1;
}
