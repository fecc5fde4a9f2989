// The sandbox's ordinary behaviour, for every method that works here: exit codes, the
// cleared environment, the output cap, the only writable place, concurrency, overhead.
#include <algorithm>
#include <cstdlib>
#include <dirent.h>
#include <sys/stat.h>
#include <thread>

#include "mesh/errors.h"
#include "sandbox_fixtures.h"

using namespace dgp;
using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

int open_fds() {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator("/proc/self/fd")) ++count;
  return count;
}

}  // namespace

TEST_CASE("run_sandboxed refuses a spec it cannot run", "[sandbox]") {
  TempDir dir;
  SandboxSpec spec;
  spec.work_dir = dir.path;
  CHECK_THROWS_AS(run_sandboxed(spec), InvalidInput);
  spec.argv = {"true"};
  CHECK_THROWS_AS(run_sandboxed(spec), InvalidInput);
  spec.argv = {"/bin/true"};
  spec.work_dir = dir.path / "absent";
  CHECK_THROWS_AS(run_sandboxed(spec), InvalidInput);
}

TEST_CASE("A command runs with a cleared environment as an unprivileged user", "[sandbox]") {
  setenv("DGP_SANDBOX_TEST_SECRET", "leaked", 1);
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    const auto outcome = run_sandboxed(small_spec(dir.path, {hostile("escape"), "env"}), method);
    CHECK(outcome.method == method);
    CHECK(outcome.exited_cleanly());
    CHECK(outcome.describe() == "exited with code 0");
    CHECK(contains(outcome.output, "PATH=/usr/bin:/bin\n"));
    CHECK_FALSE(contains(outcome.output, "DGP_SANDBOX_TEST_SECRET"));
    if (geteuid() == 0) CHECK_FALSE(contains(outcome.output, "uid 0\n"));
  }
}

TEST_CASE("Exit codes and signals are reported as they happened", "[sandbox]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    const auto three = run_sandboxed(small_spec(dir.path, {hostile("crash"), "exit3"}), method);
    CHECK(three.exit_code == 3);
    CHECK(three.signal == 0);
    CHECK_FALSE(three.exited_cleanly());
    CHECK(three.describe() == "exited with code 3");
    const auto absent = run_sandboxed(small_spec(dir.path, {dir.path / "absent"}), method);
    CHECK_FALSE(absent.exited_cleanly());
    CHECK_FALSE(absent.describe().empty());
  }
}

TEST_CASE("Output is kept up to the cap and drained to the end", "[sandbox]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    // 4 MiB on stdout and 2 MiB on stderr through a 64 KiB cap: the child never blocks.
    const auto outcome =
        run_sandboxed(small_spec(dir.path, {hostile("flood"), "finite", "4"}), method);
    CHECK(outcome.exited_cleanly());
    CHECK(outcome.output_truncated);
    CHECK(outcome.output.size() == std::size_t{64} << 10);
    CHECK(outcome.describe() == "exited with code 0; output cut at 64 KiB");
    CHECK(outcome.wall_seconds < 4);
  }
}

TEST_CASE("The work dir is the only writable place", "[sandbox]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    TempDir outside;
    const auto inside = dir.path / "inside.txt";
    const auto escaped = outside.path / "escaped.txt";
    CHECK(run_sandboxed(small_spec(dir.path, {hostile("escape"), "write", inside}), method)
              .exited_cleanly());
    CHECK(fs::exists(inside));
    if (method == SandboxMethod::RlimitsOnly && geteuid() != 0) continue;  // nothing hides it
    const auto outcome =
        run_sandboxed(small_spec(dir.path, {hostile("escape"), "write", escaped}), method);
    CHECK_FALSE(outcome.exited_cleanly());
    CHECK_FALSE(fs::exists(escaped));
    CHECK_FALSE(contains(outcome.output, "ESCAPED"));
  }
}

TEST_CASE("Concurrent launches neither block nor disturb each other", "[sandbox]") {
  const auto method = sandbox_method();
  const int fds_before = open_fds();
  TempDir bomb_dir;
  std::vector<TempDir> dirs(3);
  std::vector<int> clean(3, 0);
  SandboxOutcome bomb;
  {
    std::vector<std::thread> threads;
    threads.emplace_back([&] {
      auto spec = small_spec(bomb_dir.path, {hostile("forkbomb"), "bomb"});
      spec.limits.wall_seconds = 2;
      bomb = run_sandboxed(spec, method);
    });
    for (int t = 0; t < 3; ++t) {
      threads.emplace_back([&, t] {
        for (int i = 0; i < 5; ++i) {
          const auto outcome =
              run_sandboxed(small_spec(dirs[t].path, {hostile("escape"), "env"}), method);
          clean[t] += outcome.exited_cleanly() ? 1 : 0;
        }
      });
    }
    for (auto& thread : threads) thread.join();
  }
  CHECK(bomb.timed_out);
  CHECK(clean == std::vector<int>{5, 5, 5});
  CHECK(open_fds() == fds_before);
  CHECK(sandbox_processes_after_kill() == 0);
}

TEST_CASE("The chosen method passes its trial, and each launch is cheap", "[sandbox]") {
  CHECK(sandbox_trial(sandbox_method()).empty());
  CHECK(sandbox_warning().empty() == (sandbox_method() == SandboxMethod::Bubblewrap));
  for (auto method : working_methods()) {
    TempDir dir;
    std::vector<double> seconds;
    for (int i = 0; i < 15; ++i) {
      const auto outcome = run_sandboxed(small_spec(dir.path, {"/bin/true"}), method);
      REQUIRE(outcome.exited_cleanly());
      seconds.push_back(outcome.wall_seconds);
    }
    std::nth_element(seconds.begin(), seconds.begin() + 7, seconds.end());
    WARN(to_string(method) << ": median launch of /bin/true " << seconds[7] * 1000 << " ms");
    CHECK(seconds[7] < 0.5);
  }
}

// Run by CTest with DGP_SANDBOX set (tests/grader/sandbox.cmake), hence hidden.
TEST_CASE("DGP_SANDBOX asks for a weaker method", "[.][sandbox_env]") {
  const char* wanted = std::getenv("DGP_SANDBOX");
  REQUIRE(wanted != nullptr);
  const auto method =
      std::string(wanted) == "unshare" ? SandboxMethod::Unshare : SandboxMethod::RlimitsOnly;
  if (sandbox_trial(method).empty()) CHECK(sandbox_method() == method);
  CHECK(static_cast<int>(sandbox_method()) >= static_cast<int>(method));
  CHECK(contains(sandbox_warning(), std::string("DGP_SANDBOX asks for ") + to_string(method)));
  TempDir dir;
  const auto outcome = run_sandboxed(small_spec(dir.path, {hostile("crash"), "exit3"}));
  CHECK(outcome.method == sandbox_method());
  CHECK(outcome.exit_code == 3);
}
