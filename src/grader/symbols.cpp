// The symbol check on the student's objects (never on track_side.o): what an object needs
// from outside (undefined symbols), what it defines, and the sections that would run code
// before main.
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
    const bool is_part =
        file.size() >= ban.file.size() && file.substr(file.size() - ban.file.size()) == ban.file;
    if (is_part && starts_with(name, ban.prefix)) {
      return "calls " + std::string(name) + ": " + std::string(ban.file) +
             " must solve its part itself, without the framework's " +
             std::string(ban.prefix.substr(0, ban.prefix.size() - 2));
    }
  }
  return "";
}

// Why a call (an undefined symbol) is not allowed, or "".
std::string call_offence(std::string_view symbol, std::string_view file) {
  const auto name = bare_name(symbol);
  if (std::string part = part_offence(name, file); !part.empty()) return part;
  if (starts_with(name, "dgp::reference::"))
    return "calls " + std::string(name) + ": the reference solution is off limits";
  if (std::find(kForbiddenCalls.begin(), kForbiddenCalls.end(), name) != kForbiddenCalls.end())
    return "calls " + std::string(name) + "(): process and network calls are not allowed";
  return "";
}

// Functions a submission must not replace even as an inline or template instance: the
// allocator, the sanitizers' and the C++ runtime's hooks, the track registry, the clocks.
constexpr std::array<std::string_view, 13> kHookPrefixes = {"operator new",
                                                            "operator delete",
                                                            "__cxa_",
                                                            "__libc_",
                                                            "__gxx_",
                                                            "_init",
                                                            "_fini",
                                                            "dgp::register_track",
                                                            "dgp::track_named",
                                                            "dgp::student_track",
                                                            "dgp::reference_track",
                                                            "dgp::default_track",
                                                            "dgp::linked_tracks"};
constexpr std::array<std::string_view, 10> kAllocationFunctions = {
    "malloc",         "calloc",   "realloc", "free",    "aligned_alloc",
    "posix_memalign", "memalign", "valloc",  "pvalloc", "reallocarray"};

// <new>'s inline placement forms, operator new(unsigned long, void*), are no allocator.
bool is_placement(std::string_view name) {
  return (starts_with(name, "operator new") || starts_with(name, "operator delete")) &&
         name.ends_with(", void*)");
}

bool is_hook(std::string_view name) {
  if (is_placement(name)) return false;
  const bool clock_now =
      starts_with(name, "std::chrono::") && name.find("clock::now") != std::string_view::npos;
  return name == "main" || clock_now ||
         std::find(kAllocationFunctions.begin(), kAllocationFunctions.end(), name) !=
             kAllocationFunctions.end() ||
         std::any_of(kHookPrefixes.begin(), kHookPrefixes.end(),
                     [&](auto prefix) { return starts_with(name, prefix); }) ||
         std::any_of(kSanitizerPrefixes.begin(), kSanitizerPrefixes.end(),
                     [&](auto prefix) { return starts_with(name, prefix); });
}

// "vtable for dgp::student::X" -> "dgp::student::X": the class's own data.
bool is_student_name(std::string_view name) {
  for (std::string_view prefix : {"vtable for ", "typeinfo for ", "typeinfo name for ",
                                  "guard variable for ", "VTT for ", "construction vtable for "})
    if (starts_with(name, prefix)) name.remove_prefix(prefix.size());
  return starts_with(name, "dgp::student::");
}

// Why a definition is not allowed, or "". Internal-linkage symbols never leave the object;
// COMDAT instances of inline functions and templates are dropped for the framework's own
// copy or give the same code; an external definition must be the student's.
std::string definition_offence(const ObjectSymbol& symbol, bool sanitized) {
  std::string_view name = symbol.name;
  // AddressSanitizer's marker beside each instrumented global: judged as that global.
  if (sanitized && starts_with(name, "__odr_asan.")) name.remove_prefix(11);
  if (symbol.ifunc)
    return "defines " + symbol.name +
           " as an indirect function: its resolver would run before main";
  if (symbol.local) return "";
  if (is_hook(name)) {
    return "defines " + symbol.name +
           ": the allocator, the clocks, main, the track registry and "
           "the sanitizer and runtime hooks belong to the framework";
  }
  if (starts_with(name, "dgp::reference::"))
    return "defines " + symbol.name + ": the reference namespace belongs to the framework";
  if (symbol.weak && symbol.comdat) return "";
  if (is_student_name(name)) return "";
  return "defines " + symbol.name +
         ": a submission may define only dgp::student:: functions and "
         "internal helpers (static or in an unnamed namespace)";
}

// ".init_array.00101" -> 101; -1 for a section without a priority.
int priority_of(std::string_view section, std::string_view kind) {
  if (section.size() != kind.size() + 6 || section[kind.size()] != '.') return -1;
  int priority = 0;
  for (char c : section.substr(kind.size() + 1)) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    priority = priority * 10 + (c - '0');
  }
  return priority;
}

// Why a section is not allowed, or "". Ordinary static initialisers (.init_array) run
// after the runner's sandbox filter is installed (its constructor has priority
// kRunnerFilterPriority); anything that would run earlier is refused. Sanitizer builds add
// the compiler's own module constructors at priority kSanitizerPriority.
std::string section_offence(std::string_view section, bool sanitized) {
  for (std::string_view kind : {".init_array", ".fini_array"}) {
    if (!starts_with(section, kind) || section == kind) continue;
    const int priority = priority_of(section, kind);
    if (sanitized && priority == kSanitizerPriority) return "";
    return "has a constructor or destructor with a priority (" + std::string(section) +
           "): it could run before the runner's sandbox filter";
  }
  for (std::string_view kind : {".preinit_array", ".ctors", ".dtors"}) {
    if (starts_with(section, kind))
      return "has a " + std::string(kind) + " section: code that runs before main is refused";
  }
  return "";
}

}  // namespace

std::string check_object_symbols(const ObjectFile& object, const std::string& file,
                                 bool sanitized) {
  std::string verdict;
  auto add = [&](const std::string& why) {
    if (!why.empty() && verdict.find(file + " " + why + "\n") == std::string::npos)
      verdict += file + " " + why + "\n";
  };
  for (const std::string& section : object.sections) {
    std::string why = section_offence(section, sanitized);
    if (!why.empty() && !starts_with(section, ".rela")) add(why);
  }
  for (const ObjectSymbol& symbol : object.symbols) {
    add(symbol.defined ? definition_offence(symbol, sanitized) : call_offence(symbol.name, file));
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
