#pragma once
// The files between the trusted judge and the untrusted runner (one work folder per test):
//   task.json    written by the judge: the test, its part, the track, the input mesh file,
//                and the part's payload (A1: the operations to run; part.h);
//   result.json  written by the runner: the name of the raw dump of the resulting mesh
//                (raw_dump.h) and the part's payload (A1: one outcome per operation run).
// The judge parses result.json defensively: it comes from a process running student code;
// this file checks the framework's fields, the part's reader checks its payload.
// Under the grader, the runner sends its result over a pipe (fd 3) as one bundle, never as
// files of the task folder, which the student's code could replace.

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "mesh/handles.h"

namespace dgp {
class Mesh;
}

namespace dgp::grader {

enum class OutcomeStatus { Returned, Refused, Threw, NotImplemented, Stopped };
const char* to_string(OutcomeStatus status);  // "returned", "refused", "threw", ...
// \throw InvalidInput for an unknown name.
OutcomeStatus outcome_status_named(std::string_view name);

// One test's task. The framework's fields are these; the part's own (its operations, its
// queries, ...) are the other members of task.json, in `payload` (part.h).
struct Task {
  std::string test;                 // catalog id, for messages
  std::string part;                 // which part runs it (PartRunner::part)
  std::string track = "student";    // whose functions run
  std::string local_ops_track;      // whose local operations Ops calls; "" = track
  bool checked = true;              // Ops validates after each operation (and refusals)
  std::string input = "input.obj";  // relative to the task's folder
  std::string mesh = "result.raw";  // where the runner dumps the resulting mesh
  nlohmann::json payload = nlohmann::json::object();  // the part's members
  bool operator==(const Task&) const = default;
};

// What the runner reports. `stopped` says why the part did not run at all (a track or a
// part this runner lacks); the part's own report is the other members of result.json, in
// `payload`: written by untrusted code, so only the part's reader (which checks every
// field and bounds every list) may look inside.
struct RunResult {
  std::string mesh = "result.raw";
  std::string stopped;
  nlohmann::json payload = nlohmann::json::object();
  bool operator==(const RunResult&) const = default;
};

// \throw IOError naming the file.
void write_task(const Task& task, const std::filesystem::path& path);
// \throw IOError naming the file and what is wrong (unparsable, a missing or mistyped field).
Task read_task(const std::filesystem::path& path);

void write_result(const RunResult& result, const std::filesystem::path& path);
// Reads a result written by untrusted code: files over 16 MiB refused, JSON nested at most
// kMaxJsonDepth deep, the framework's fields type-checked, a mesh name that is a plain file
// name; the payload is left to the part's reader. \throw IOError naming the file and the
// first problem.
RunResult read_result(const std::filesystem::path& path);

// JSON from untrusted code nests at most this deep (a real result needs 6); the depth is
// checked before parsing, so 16 MiB of '[' costs one scan, not a tree.
inline constexpr std::size_t kMaxJsonDepth = 16;

// The result bundle the runner writes to its result descriptor: the 8 bytes "DGPRES01",
// the size of result.json's text (uint64, host order), that text, the size of the raw
// dump (uint64), the raw dump (raw_dump.h).
std::string encode_result_bundle(const RunResult& result, const std::string& raw_dump);
struct ResultBundle {
  RunResult result;
  std::string raw_dump;
};
// Splits and parses a bundle from untrusted code, as read_result does a file; the sizes
// must add up exactly. \throw IOError naming `name` and the first problem.
ResultBundle decode_result_bundle(std::string_view bytes,
                                  const std::string& name = "the runner's result");

// What a correct runner can send for a test on `input` with `items` operations or queries,
// with a wide margin: a real result is kilobytes. The raw dump takes 28 to 32 bytes per
// element and each operation adds a few elements; a BVH node and an outcome are far
// below their allowance. Anything larger is refused unread.
std::size_t result_bundle_limit(const Mesh& input, std::size_t items);

}  // namespace dgp::grader
