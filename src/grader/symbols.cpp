// The symbol check on the student's objects (never on track_side.o): what an object needs
// from outside (undefined symbols) and what it defines, as `nm -C` prints them.
#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>
#include <string_view>

#include "grader/submission_internal.h"

namespace dgp::grader::detail {
namespace {

// Process, network and loader calls; `syscall` would reach all of them by number. `kill`
// too: the grader's processes are the only ones a submission could reach.
constexpr std::array<std::string_view, 28> kForbiddenCalls = {
    "system",  "popen",       "execl",        "execlp",  "execle",     "execv",   "execvp",
    "execvpe", "execve",      "execveat",     "fexecve", "fork",       "vfork",   "clone",
    "clone3",  "posix_spawn", "posix_spawnp", "socket",  "socketpair", "connect", "bind",
    "listen",  "accept",      "dlopen",       "dlmopen", "ptrace",     "syscall", "kill"};

constexpr std::array<std::string_view, 6> kSanitizerPrefixes = {
    "__asan_", "__ubsan_", "__sanitizer_", "__lsan_", "__msan_", "__tsan_"};

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// "system@GLIBC_2.2.5" -> "system"; "dgp::reference::flip_edge(dgp::Mesh&, dgp::Edge)" stays.
std::string_view bare_name(std::string_view symbol) {
  const auto at = symbol.find('@');
  return at == std::string_view::npos ? symbol : symbol.substr(0, at);
}

// Framework code that solves an assignment part: off limits in that part's file only (the
// framework's own BVH and closest points would make A6 a one-line call).
struct PartBan {
  std::string_view file;
  std::string_view prefix;
};
constexpr std::array<PartBan, 1> kPartBans = {{{"student/queries.cpp", "dgp::query::"}}};

std::string part_offence(std::string_view name, std::string_view file) {
  for (const PartBan& ban : kPartBans) {
    const bool is_part = file.size() >= ban.file.size() &&
                         file.substr(file.size() - ban.file.size()) == ban.file;
    if (is_part && starts_with(name, ban.prefix)) {
      return "calls " + std::string(name) + ": " + std::string(ban.file) +
             " must solve its part itself, without the framework's " +
             std::string(ban.prefix.substr(0, ban.prefix.size() - 2));
    }
  }
  return "";
}

std::string offence(std::string_view symbol, bool defined, std::string_view file) {
  const auto name = bare_name(symbol);
  if (!defined) {
    if (std::string part = part_offence(name, file); !part.empty()) return part;
  }
  if (starts_with(name, "dgp::reference::")) {
    return defined ? std::string("defines ") + std::string(name) +
                         ": the reference namespace belongs to the framework"
                   : std::string("calls ") + std::string(name) +
                         ": the reference solution is off limits";
  }
  if (!defined &&
      std::find(kForbiddenCalls.begin(), kForbiddenCalls.end(), name) != kForbiddenCalls.end()) {
    return "calls " + std::string(name) + "(): process and network calls are not allowed";
  }
  if (defined &&
      (name == "main" || std::any_of(kSanitizerPrefixes.begin(), kSanitizerPrefixes.end(),
                                     [&](auto prefix) { return starts_with(name, prefix); }))) {
    return "defines " + std::string(name) + ": main and sanitizer hooks belong to the framework";
  }
  return "";
}

}  // namespace

std::string check_symbols(const std::string& nm_output, const std::string& file) {
  std::istringstream lines(nm_output);
  std::string line;
  std::string verdict;
  while (std::getline(lines, line)) {
    // "<value> <type> <name>" for a definition, "<spaces> U <name>" for an undefined one.
    std::istringstream fields(line);
    std::string first;
    std::string type;
    fields >> first;
    const bool undefined = first == "U" || first == "w" || first == "v";
    if (!undefined) fields >> type;
    if (!undefined && (type.size() != 1 || type == "U")) continue;
    std::string name;
    std::getline(fields >> std::ws, name);
    if (name.empty()) continue;
    // Lower-case types other than w/v are local symbols: not reachable from outside.
    const bool defined = !undefined && std::isupper(static_cast<unsigned char>(type[0]));
    if (!undefined && !defined) continue;
    const auto why = offence(name, defined, file);
    if (!why.empty() && verdict.find(why) == std::string::npos) {
      verdict += file + " " + why + "\n";
    }
  }
  return verdict;
}

std::string first_lines(const std::string& text, std::size_t lines) {
  std::size_t end = 0;
  for (std::size_t i = 0; i < lines; ++i) {
    const auto newline = text.find('\n', end);
    if (newline == std::string::npos) return text;
    end = newline + 1;
  }
  return text.substr(0, end);
}

}  // namespace dgp::grader::detail
