#pragma once
// One descriptor per assignment function, generated from the list in track.h: its name,
// kind, handout section and, deduced from its function type, the element a local operation
// takes, or an algorithm's options schema and entry point. The CLI (`dgp apply`, `dgp run`),
// the viewer, Ops and the grader read this table, so nothing lists the functions again.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "assignment/options.h"
#include "assignment/track.h"

namespace dgp {

class Ops;

enum class FunctionKind { LocalOperation, Algorithm, Query };
std::string_view to_string(FunctionKind kind);  // "local operation", "algorithm", "query"

struct FunctionInfo {
  std::string_view name;  // "loop_subdivide"
  FunctionKind kind;
  std::string_view section;              // "A2 §4"; part() = "A2"
  std::string_view element;              // "edge" | "face" for local operations, "" otherwise
  std::vector<OptionInfo> (*options)();  // algorithms only, else nullptr
  // Algorithms only, else nullptr: runs `track`'s function on ops with the "key=value"
  // settings applied to the defaults. \throw InvalidInput for a bad setting (before the
  // function runs), or whatever the function throws.
  void (*run)(const Track& track, Ops& ops, std::span<const std::string> settings);

  std::string_view part() const;  // the section up to its first space
};

// Throws what info.run() would throw for these settings, without running anything: an
// unknown key (naming the known ones), a value of the wrong type, out of range or not one
// of the choices. \throw InvalidInput; also for a function that is not an algorithm.
void check_settings(const FunctionInfo& info, std::span<const std::string> settings);

// Every assignment function, in list order [O(1)].
std::span<const FunctionInfo> assignment_functions();
// The function called `name`. \throw InvalidInput naming the known ones.
const FunctionInfo& assignment_function(std::string_view name);

// A local operation's short name on the command line and in journal labels: its name
// without the element ("flip" for flip_edge), unless an earlier operation already has
// that short name (collapse_face stays collapse_face next to collapse_edge).
std::string_view short_name(const FunctionInfo& info);
// The local operation called `name`, by its name or short name ("split_edge" or "split").
// \throw InvalidInput naming the local operations, for anything else.
const FunctionInfo& local_operation(std::string_view name);

// The list's name of a Track member: function_name<&Track::flip_edge> is "flip_edge".
template <auto member>
struct FunctionName;
#define DGP_FUNCTION_NAME_(Type, function, ...)     \
  template <>                                       \
  struct FunctionName<&Track::function> {           \
    static constexpr const char* value = #function; \
  };
DGP_ASSIGNMENT_FUNCTIONS(DGP_FUNCTION_NAME_)
#undef DGP_FUNCTION_NAME_
template <auto member>
inline constexpr const char* function_name = FunctionName<member>::value;

}  // namespace dgp
