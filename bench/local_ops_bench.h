#pragma once
// Shared by the local-operation benchmark files (local_ops.cpp, local_ops_journal.cpp).

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace dgp::bench {

// Seconds of this thread's CPU time: unlike wall-clock time it does not count the time
// other processes had the core, so it stays meaningful on a loaded machine.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Timing {
  double wall = 0, cpu = 0;  // seconds
};

// The wall-clock and CPU time taken by f().
template <class F>
Timing timed(F&& f) {
  const double cpu = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  f();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {wall, thread_cpu_seconds() - cpu};
}

// Per-iteration times of one repetition. Google Benchmark reports the mean wall time; one
// preemption on a loaded machine moves a mean of short batches a lot, so the medians of
// the wall and CPU times are also reported, as the counters "median_ns" and "cpu_ns"
// (summarize_local_ops.py reads them).
class Samples {
 public:
  // Sets the iteration's time to the wall time divided by `per` and keeps both times.
  void add(benchmark::State& state, Timing t, double per = 1.0) {
    state.SetIterationTime(t.wall / per);
    wall_.push_back(t.wall / per);
    cpu_.push_back(t.cpu / per);
  }
  void report(benchmark::State& state, const std::string& prefix = {}) {
    if (wall_.empty()) return;
    state.counters[prefix + "median_ns"] = median(wall_) * 1e9;
    state.counters[prefix + "cpu_ns"] = median(cpu_) * 1e9;
  }
  double median_cpu() { return median(cpu_); }

 private:
  static double median(std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
  std::vector<double> wall_, cpu_;
};

// DGP_BENCH_REPETITIONS, default 5.
int repetitions();

// Registers a manually timed benchmark with a fixed iteration count, reported in ns as
// medians (and the other aggregates) of repetitions().
void add(const std::string& name, int iterations, std::function<void(benchmark::State&)> body);

// The journal benchmarks (local_ops_journal.cpp).
void register_journal();

}  // namespace dgp::bench
