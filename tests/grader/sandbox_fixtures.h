#pragma once
// Shared by the sandbox, intake and hostile-submission tests: scratch directories, whole
// files read as text, the hostile helpers, the methods that work on this machine, and a
// count of sandbox processes still alive.

#include <chrono>
#include <dirent.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <catch2/catch.hpp>

#include "grader/sandbox.h"

namespace dgp::grader::testing {

namespace fs = std::filesystem;

// A fresh directory under the system's temporary directory, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "dgp-sandbox-test-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() {
    std::error_code error;
    fs::remove_all(path, error);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// The whole of `path` ("" when it cannot be read).
inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string hostile(const std::string& name) {
  return std::string(DGP_HOSTILE_DIR) + "/dgp_hostile_" + name;
}

// The methods whose trial launch works here; each skipped one is reported once.
inline const std::vector<SandboxMethod>& working_methods() {
  static const std::vector<SandboxMethod> methods = [] {
    std::vector<SandboxMethod> result;
    for (auto method :
         {SandboxMethod::Bubblewrap, SandboxMethod::Unshare, SandboxMethod::RlimitsOnly}) {
      const auto why = sandbox_trial(method);
      if (why.empty()) {
        result.push_back(method);
      } else {
        WARN("skipping sandbox method " << to_string(method) << ": " << why);
      }
    }
    return result;
  }();
  return methods;
}

// Appended to every helper's arguments (the helpers ignore it), so that the processes of
// this test program can be told apart from other sandboxes running at the same time.
inline std::string process_token() { return "dgp-test-" + std::to_string(getpid()); }

// Small limits, so that a hostile helper is stopped quickly.
inline SandboxSpec small_spec(const fs::path& work_dir, std::vector<std::string> argv) {
  SandboxSpec spec;
  spec.argv = std::move(argv);
  if (spec.argv.front().rfind(DGP_HOSTILE_DIR, 0) == 0) spec.argv.push_back(process_token());
  spec.work_dir = work_dir;
  spec.limits.cpu_seconds = 2;
  spec.limits.wall_seconds = 5;
  spec.limits.memory_bytes = std::size_t{256} << 20;
  spec.limits.file_bytes = std::size_t{1} << 20;
  spec.limits.processes = 16;
  spec.limits.output_bytes = std::size_t{64} << 10;
  return spec;
}

// Live processes (not zombies) started by this test program's sandboxes.
inline int live_sandbox_processes() {
  const auto token = process_token();
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const auto name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    // A process may end while it is read: the read then throws (ESRCH), and it is gone.
    std::string arguments;
    try {
      std::ifstream cmdline(entry.path() / "cmdline");
      arguments.assign(std::istreambuf_iterator<char>(cmdline), {});
    } catch (const std::ios_base::failure&) {
      continue;
    }
    if (arguments.find(token + '\0') == std::string::npos) continue;
    std::ifstream status(entry.path() / "status");
    std::string line;
    bool zombie = false;
    while (std::getline(status, line)) {
      if (line.rfind("State:", 0) == 0) zombie = line.find('Z') != std::string::npos;
    }
    if (!zombie) ++count;
  }
  return count;
}

// live_sandbox_processes() once it reaches 0, or after 3 s: SIGKILL takes a moment.
inline int sandbox_processes_after_kill() {
  for (int i = 0; i < 30; ++i) {
    if (live_sandbox_processes() == 0) return 0;
    usleep(100000);
  }
  return live_sandbox_processes();
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace dgp::grader::testing
