// The judge's timed runs (timing.h), shared by the parts' time tests.

#include "grader/timing.h"

#include <algorithm>
#include <cstdio>

namespace dgp::grader::timing {

namespace fs = std::filesystem;

Timed run_in(const fs::path& runner, const fs::path& folder, const std::string& name,
             const Task& task, double timeout, std::size_t result_bytes) {
  const fs::path dir = folder / name;
  fs::create_directories(dir);
  fs::copy_file(folder / task.input, dir / task.input, fs::copy_options::overwrite_existing);
  write_task(task, dir / "task.json");
  return {launch_runner(runner, dir, timeout, result_bytes), dir};
}

Baseline baseline([[maybe_unused]] const fs::path& graded,
                  [[maybe_unused]] const std::string& graded_track) {
#ifdef DGP_REFERENCE_RUNNER_PATH
  return {DGP_REFERENCE_RUNNER_PATH, "reference"};
#else
  return {graded, graded_track};
#endif
}

double best_cpu(const fs::path& runner, const fs::path& folder, const std::string& name,
                const Task& task, double timeout, std::size_t result_bytes, std::string& failure) {
  double best = 0;
  for (int k = 0; k < 2; ++k) {
    const Timed run = run_in(runner, folder, name + std::to_string(k), task, timeout, result_bytes);
    if (!run.launch.exited_cleanly) {
      failure = "the " + name + " run " + run.launch.describe;
      return 0;
    }
    best = k == 0 ? run.launch.cpu_seconds : std::min(best, run.launch.cpu_seconds);
  }
  return best;
}

namespace {

std::string formatted(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}
}  // namespace

std::string seconds(double s) { return formatted("%.3f s", s); }
std::string number(double x) { return formatted("%.3g", x); }

}  // namespace dgp::grader::timing
