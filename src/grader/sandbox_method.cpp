// Choosing the method (a trial launch of each, strongest first) and describing outcomes.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "grader/sandbox.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

std::string seconds(double value) {
  char text[32];
  if (std::abs(value - std::round(value)) < 1e-9) {
    std::snprintf(text, sizeof text, "%.0f s", value);
  } else {
    std::snprintf(text, sizeof text, "%.1f s", value);
  }
  return text;
}

std::string signal_phrase(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* description = sigdescr_np(sig);
  std::string text = abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
  if (description) {
    std::string lower = description;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    text += " (" + lower + ")";
  }
  return text;
}

bool mentions(const std::string& output, const char* text) {
  return output.find(text) != std::string::npos;
}

bool starts_with_any(const std::string& text, std::initializer_list<const char*> prefixes) {
  for (const char* prefix : prefixes) {
    if (text.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

struct Choice {
  SandboxMethod method = SandboxMethod::RlimitsOnly;
  std::string warning;
};

SandboxMethod first_method() {
  const char* wanted = std::getenv("DGP_SANDBOX");
  const std::string name = wanted ? wanted : "";
  if (name == "unshare") return SandboxMethod::Unshare;
  if (name == "rlimits") return SandboxMethod::RlimitsOnly;
  return SandboxMethod::Bubblewrap;
}

Choice choose() {
  Choice choice;
  const SandboxMethod first = first_method();
  if (first != SandboxMethod::Bubblewrap) {
    choice.warning = std::string("DGP_SANDBOX asks for ") + to_string(first) + "; ";
  }
  for (auto method : {SandboxMethod::Bubblewrap, SandboxMethod::Unshare}) {
    if (static_cast<int>(method) < static_cast<int>(first)) continue;
    const std::string why = sandbox_trial(method);
    if (why.empty()) {
      choice.method = method;
      if (method != SandboxMethod::Bubblewrap) {
        choice.warning +=
            "sandbox: unshare + setpriv + prlimit (no bubblewrap): the file "
            "system is hidden by permissions only";
      }
      return choice;
    }
    choice.warning += why + "; ";
  }
  choice.warning +=
      "sandbox: rlimits only: the command sees the network and the file system, and its "
      "writes have no disk quota";
  if (geteuid() != 0) choice.warning += ", and its process count is not limited";
  return choice;
}

}  // namespace

const char* to_string(SandboxMethod method) {
  switch (method) {
    case SandboxMethod::Bubblewrap: return "bubblewrap";
    case SandboxMethod::Unshare: return "unshare";
    case SandboxMethod::RlimitsOnly: return "rlimits";
  }
  return "unknown";
}

std::string SandboxOutcome::describe() const {
  std::string text;
  if (timed_out) {
    text = "timed out after " + seconds(limits.wall_seconds) + " (wall clock)";
  } else if (cpu_exceeded) {
    text = "CPU limit of " + seconds(limits.cpu_seconds) + " exceeded";
  } else if (exit_code == 127 &&
             starts_with_any(
                 output, {"sandbox: ", "bwrap: ", "unshare: ", "setpriv: ", "prlimit: ", "sh: "})) {
    text = "could not start (" + output.substr(0, output.find('\n')) + ")";
  } else if (signal != 0) {
    text = "killed by " + signal_phrase(signal);
  } else if (exit_code >= 0) {
    text = "exited with code " + std::to_string(exit_code);
  } else {
    text = "did not start (" + output.substr(0, output.find('\n')) + ")";
  }
  if (!exited_cleanly() &&
      (mentions(output, "std::bad_alloc") || mentions(output, "hard rss limit") ||
       mentions(output, "out of memory"))) {
    text += ", out of memory (limit " + std::to_string(limits.memory_bytes >> 20) + " MiB)";
  }
  if (output_truncated) {
    text += "; output cut at " + std::to_string(limits.output_bytes >> 10) + " KiB";
  }
  return text;
}

std::string sandbox_trial(SandboxMethod method) {
  std::string pattern = (fs::temp_directory_path() / "dgp-sandbox-trial-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    return std::string(to_string(method)) + ": no temporary directory";
  }
  SandboxSpec spec;
  spec.argv = {"/bin/true"};
  spec.work_dir = pattern;
  spec.limits.cpu_seconds = 5;
  spec.limits.wall_seconds = 10;
  const auto outcome = run_sandboxed(spec, method);
  std::error_code error;
  fs::remove_all(pattern, error);
  if (outcome.exited_cleanly()) return "";
  std::string why = std::string(to_string(method)) + " failed its trial: " + outcome.describe();
  const auto line = outcome.output.substr(0, outcome.output.find('\n'));
  if (!line.empty() && outcome.describe().find(line) == std::string::npos) why += ": " + line;
  return why;
}

namespace {
const Choice& cached_choice() {
  static std::once_flag once;
  static Choice choice;
  std::call_once(once, [] { choice = choose(); });
  return choice;
}
}  // namespace

SandboxMethod sandbox_method() { return cached_choice().method; }

std::string sandbox_warning() { return cached_choice().warning; }

SandboxOutcome run_sandboxed(const SandboxSpec& spec) {
  return run_sandboxed(spec, sandbox_method());
}

}  // namespace dgp::grader
