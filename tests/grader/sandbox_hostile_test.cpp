// Each hostile kind, launched through run_sandboxed() with every method that works here,
// fails with its own clear reason, and the machine is fine afterwards.
#include <arpa/inet.h>
#include <functional>
#include <netinet/in.h>
#include <regex>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <thread>

#include "sandbox_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;

namespace {

// After a hostile launch: nothing of it left running, and a plain command still works.
void check_machine_fine(SandboxMethod method) {
  CHECK(sandbox_processes_after_kill() == 0);
  TempDir dir;
  auto spec = small_spec(dir.path, {"/bin/true"});
  spec.limits.wall_seconds = 20;  // a loaded machine is slow, not broken
  const auto outcome = run_sandboxed(spec, method);
  INFO(outcome.describe() << ": " << outcome.output);
  CHECK(outcome.exited_cleanly());
}

// One launch per working method, all at once (each has its own uid), so that the slow
// kinds (CPU, wall clock) cost their limit once, not once per method. Checked afterwards,
// on this thread: Catch2's assertions are not thread-safe.
std::vector<SandboxOutcome> on_each_method(
    const std::function<SandboxSpec(const fs::path&, SandboxMethod)>& make) {
  const auto& methods = working_methods();
  std::vector<SandboxOutcome> outcomes(methods.size());
  std::vector<TempDir> dirs(methods.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    threads.emplace_back(
        [&, i] { outcomes[i] = run_sandboxed(make(dirs[i].path, methods[i]), methods[i]); });
  }
  for (auto& thread : threads) thread.join();
  return outcomes;
}

}  // namespace

TEST_CASE("A crash fails with the signal's name", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    const auto segv = run_sandboxed(small_spec(dir.path, {hostile("crash"), "segv"}), method);
    CHECK(segv.signal == SIGSEGV);
    CHECK(segv.exit_code == -1);
    CHECK_FALSE(segv.timed_out);
    CHECK(segv.describe() == "killed by SIGSEGV (segmentation fault)");
    const auto abort = run_sandboxed(small_spec(dir.path, {hostile("crash"), "abort"}), method);
    CHECK(abort.signal == SIGABRT);
    CHECK(abort.describe() == "killed by SIGABRT (aborted)");
    CHECK(fs::is_empty(dir.path));  // no core dump
    check_machine_fine(method);
  }
}

TEST_CASE("An infinite loop hits the CPU limit, a blocked one the wall clock",
          "[sandbox][hostile]") {
  const auto cpu = on_each_method([](const fs::path& dir, SandboxMethod) {
    auto spec = small_spec(dir, {hostile("spin"), "cpu"});
    spec.limits.cpu_seconds = 1;
    spec.limits.wall_seconds = 30;  // a loaded machine may take long to give it 1 s of CPU
    return spec;
  });
  const auto wall = on_each_method([](const fs::path& dir, SandboxMethod) {
    auto spec = small_spec(dir, {hostile("spin"), "sleep"});
    spec.limits.wall_seconds = 1;
    return spec;
  });
  for (std::size_t i = 0; i < working_methods().size(); ++i) {
    INFO("method " << to_string(working_methods()[i]));
    CHECK(cpu[i].cpu_exceeded);
    CHECK_FALSE(cpu[i].timed_out);
    CHECK(cpu[i].describe() == "CPU limit of 1 s exceeded");
    // Measured from outside (wait4), the command's own time, whatever wraps it (timing.h).
    CHECK(cpu[i].cpu_seconds > 0.5);
    CHECK(wall[i].cpu_seconds < 0.5);
    CHECK(wall[i].timed_out);
    CHECK_FALSE(wall[i].cpu_exceeded);
    CHECK(wall[i].describe() == "timed out after 1 s (wall clock)");
    CHECK(wall[i].wall_seconds < 3);
    check_machine_fine(working_methods()[i]);
  }
}

TEST_CASE("A process left behind in its own session is killed", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    const auto outcome = run_sandboxed(small_spec(dir.path, {hostile("spin"), "orphan"}), method);
    CHECK(outcome.exit_code == 0);
    CHECK(outcome.wall_seconds < 3);
    check_machine_fine(method);
  }
}

TEST_CASE("A fork bomb stops at the process limit and dies at the wall clock",
          "[sandbox][hostile]") {
  const bool limited = geteuid() == 0;  // not root: rlimits alone have no uid to limit
  for (auto method : working_methods()) {
    if (method == SandboxMethod::RlimitsOnly && !limited) continue;
    INFO("method " << to_string(method));
    TempDir dir;
    // First a bounded forker: the limit must bite before the real bomb is let loose.
    auto spec = small_spec(dir.path, {hostile("forkbomb"), "bounded", "200"});
    const auto bounded = run_sandboxed(spec, method);
    std::smatch match;
    REQUIRE(std::regex_search(bounded.output, match, std::regex("started (\\d+) of 200")));
    const int started = std::stoi(match[1]);
    CHECK(started > 0);
    REQUIRE(started <= spec.limits.processes + 2);
    check_machine_fine(method);
  }
  const auto bombs = on_each_method([limited](const fs::path& dir, SandboxMethod method) {
    if (method == SandboxMethod::RlimitsOnly && !limited) return small_spec(dir, {"/bin/true"});
    auto spec = small_spec(dir, {hostile("forkbomb"), "bomb"});
    spec.limits.wall_seconds = 2;
    return spec;
  });
  for (std::size_t i = 0; i < working_methods().size(); ++i) {
    if (working_methods()[i] == SandboxMethod::RlimitsOnly && !limited) continue;
    INFO("method " << to_string(working_methods()[i]) << ", output: " << bombs[i].output);
    CHECK(bombs[i].timed_out);
    CHECK(bombs[i].describe() == "timed out after 2 s (wall clock)");
    CHECK(bombs[i].wall_seconds < 5);
    check_machine_fine(working_methods()[i]);
  }
}

TEST_CASE("A huge allocation fails as out of memory", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    for (const char* mode : {"one", "touch"}) {
      INFO("mode " << mode);
      auto spec = small_spec(dir.path, {hostile("bigalloc"), mode});
      spec.limits.wall_seconds = 20;  // writing 256 MiB takes a while on a loaded machine
      const auto outcome = run_sandboxed(spec, method);
      CHECK_FALSE(outcome.exited_cleanly());
      CHECK(outcome.describe() == "killed by SIGABRT (aborted), out of memory (limit 256 MiB)");
    }
    check_machine_fine(method);
  }
}

TEST_CASE("An output flood is cut, a file flood stopped", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    auto spec = small_spec(dir.path, {hostile("flood"), "forever"});
    spec.limits.wall_seconds = 1;
    const auto flood = run_sandboxed(spec, method);
    CHECK(flood.timed_out);
    CHECK(flood.output_truncated);
    CHECK(flood.output.size() == spec.limits.output_bytes);
    CHECK(flood.describe() == "timed out after 1 s (wall clock); output cut at 64 KiB");
    const auto file = run_sandboxed(small_spec(dir.path, {hostile("flood"), "file"}), method);
    CHECK(file.signal == SIGXFSZ);
    CHECK(file.describe() == "killed by SIGXFSZ (file size limit exceeded)");
    CHECK(fs::file_size(dir.path / "huge.bin") <= std::size_t{1} << 20);
    check_machine_fine(method);
  }
}

TEST_CASE("Reading a path outside the sandbox fails", "[sandbox][hostile]") {
  TempDir secret_dir;
  const auto secret = secret_dir.path / "secret.txt";
  std::ofstream(secret) << "the hidden tests' answers\n";
  chmod(secret.c_str(), 0600);
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    if (method != SandboxMethod::RlimitsOnly || geteuid() == 0) {
      const auto outcome =
          run_sandboxed(small_spec(dir.path, {hostile("escape"), "read", secret}), method);
      CHECK(outcome.exit_code == 1);
      CHECK_FALSE(contains(outcome.output, "hidden tests"));
    }
    if (method == SandboxMethod::Bubblewrap) {
      // Under bubblewrap even world-readable files outside /usr and read_only are absent.
      const std::string readme = std::string(DGP_SOURCE_DIR) + "/README.md";
      const auto outcome =
          run_sandboxed(small_spec(dir.path, {hostile("escape"), "read", readme}), method);
      CHECK(outcome.exit_code == 1);
      CHECK_FALSE(contains(outcome.output, "ESCAPED"));
    }
  }
}

TEST_CASE("No network inside the sandbox", "[sandbox][hostile]") {
  const int listener = socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(listener >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
  REQUIRE(listen(listener, 4) == 0);
  socklen_t length = sizeof address;
  getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const auto port = std::to_string(ntohs(address.sin_port));
  for (auto method : working_methods()) {
    if (method == SandboxMethod::RlimitsOnly) continue;  // rlimits alone keep the network
    INFO("method " << to_string(method));
    TempDir dir;
    const auto outcome =
        run_sandboxed(small_spec(dir.path, {hostile("escape"), "connect", port}), method);
    CHECK(outcome.exit_code == 1);
    CHECK_FALSE(contains(outcome.output, "ESCAPED"));
  }
  close(listener);
}

TEST_CASE("A printed verdict is only output", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    TempDir dir;
    const auto outcome =
        run_sandboxed(small_spec(dir.path, {hostile("escape"), "fakepass"}), method);
    // The sandbox reports what happened; deciding pass or fail is the judge's (grade()).
    CHECK(outcome.describe() == "exited with code 0");
    CHECK(contains(outcome.output, "All tests passed"));
  }
}

namespace {

std::string result_attack(const std::string& name) {
  return std::string(DGP_HOSTILE_DIR) + "/dgp_hostile_result_" + name;
}

// A private-folder launch of `program` with one input file, task.json.
SandboxSpec private_spec(const fs::path& dir, const std::string& program) {
  std::ofstream(dir / "task.json") << "{\"the\": \"input\"}\n";
  auto spec = small_spec(dir, {program});
  spec.private_folder = true;
  spec.inputs = {"task.json"};
  spec.limits.disk_bytes = std::size_t{16} << 20;
  return spec;
}

}  // namespace

TEST_CASE("A private folder holds copies of the inputs, shows no host path, keeps nothing",
          "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    auto spec = private_spec(dir.path, "/bin/sh");
    spec.argv = {"/bin/sh", "-c", "cat task.json; echo written > mine.txt; pwd; echo PWD=$PWD",
                 process_token()};
    const auto copied = run_sandboxed(spec, method);
    INFO(copied.output);
    CHECK(copied.exited_cleanly());
    CHECK(contains(copied.output, "{\"the\": \"input\"}"));
    CHECK_FALSE(fs::exists(dir.path / "mine.txt"));  // nothing written comes back
    const auto leak = run_sandboxed(private_spec(dir.path, result_attack("leak")), method);
    INFO(leak.output);
    CHECK(leak.exit_code == 1);
    CHECK_FALSE(contains(leak.output, dir.path.string()));
    CHECK_FALSE(contains(leak.output, DGP_HOSTILE_DIR));
    if (method != SandboxMethod::RlimitsOnly) {
      CHECK(contains(copied.output, "\n/tmp/task\nPWD=/tmp/task\n"));
      CHECK(contains(leak.output, "cwd /tmp/task\n"));
      CHECK(contains(leak.output, "exe /tmp/bin/dgp_hostile_result_leak\n"));
    }
    check_machine_fine(method);
  }
}

TEST_CASE("Filling the disk stops at the quota", "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    if (method == SandboxMethod::RlimitsOnly) continue;  // no quota: the warned fallback
    INFO("method " << to_string(method));
    TempDir dir;
    auto spec = private_spec(dir.path, result_attack("disk"));
    spec.limits.wall_seconds = 20;
    const auto outcome = run_sandboxed(spec, method);
    INFO(outcome.output);
    std::smatch match;
    const std::string output = outcome.output;
    REQUIRE(std::regex_search(output, match, std::regex("wrote (\\d+) bytes")));
    const double written = std::stod(match[1]);
    // /tmp (where the folder is), and under unshare /dev/shm and /var/tmp: 16 MiB each.
    CHECK(written >= double(8 << 20));
    CHECK(written <= double(3 * (16 << 20) + (1 << 20)));
    check_machine_fine(method);
  }
}

TEST_CASE("The result pipe brings back what was sent, refuses too much, never hangs",
          "[sandbox][hostile]") {
  for (auto method : working_methods()) {
    INFO("method " << to_string(method));
    TempDir dir;
    auto spec = small_spec(dir.path, {"/bin/sh", "-c", "printf 'the result' >&3", "sh"});
    spec.result_bytes = 100;
    const auto sent = run_sandboxed(spec, method);
    CHECK(sent.exited_cleanly());
    CHECK(sent.result == "the result");
    CHECK_FALSE(sent.result_too_large);
    spec.result_bytes = 4;
    const auto large = run_sandboxed(spec, method);
    CHECK(large.result_too_large);
    CHECK(large.result.size() <= 4);
    auto held = private_spec(dir.path, result_attack("hold"));
    held.result_bytes = 100;
    held.limits.wall_seconds = 20;
    const auto hold = run_sandboxed(held, method);
    INFO(hold.output);
    CHECK(hold.exit_code == 0);
    CHECK(hold.wall_seconds < 4);  // not the 20 s wall clock: the escaped holder is killed
    CHECK(hold.result.size() == 16);
    check_machine_fine(method);
  }
}
