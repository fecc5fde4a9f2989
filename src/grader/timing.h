#pragma once
// Tests that judge time (issue 10 §1, §4). The judge times each runner from outside, by
// the CPU time wait4 reports for it; nothing the runner says about time is trusted. The
// framework's own work (start-up, reading the mesh, writing the result) is measured by a
// run with nothing to do and taken off. The parts' time tests use these runs: A1's cost
// (parts/a1_local_ops_cost.cpp), A6's speed-up (parts/a6_queries_speedup.cpp).

#include <cstddef>
#include <filesystem>
#include <string>

#include "grader/launch.h"
#include "grader/protocol.h"

namespace dgp::grader::timing {

// Below this, a CPU time difference is measurement noise (process start-up varies by a
// few milliseconds).
inline constexpr double kResolutionSeconds = 0.005;
// The reference's own runs: trusted, so only a cap that a large test's mesh stays under.
inline constexpr std::size_t kTrustedResultBytes = std::size_t{1} << 30;

struct Timed {
  Launch launch;
  std::filesystem::path folder;
};

// Runs `task` with `runner` in folder/name, a fresh folder holding a copy of the input.
Timed run_in(const std::filesystem::path& runner, const std::filesystem::path& folder,
             const std::string& name, const Task& task, double timeout, std::size_t result_bytes);

// The runner that measures the framework's own work: the reference's when this build has
// it (a submission's runner could inflate its own start-up), else the graded one.
struct Baseline {
  std::filesystem::path runner;
  std::string track;
};
Baseline baseline(const std::filesystem::path& graded, const std::string& graded_track);

// The least CPU time of two runs of `task`: the less disturbed one; 0 with `failure` set
// when a run did not exit cleanly.
double best_cpu(const std::filesystem::path& runner, const std::filesystem::path& folder,
                const std::string& name, const Task& task, double timeout, std::size_t result_bytes,
                std::string& failure);

std::string seconds(double s);  // "0.125 s"
std::string number(double x);   // three significant digits

}  // namespace dgp::grader::timing
