#pragma once
// The files between the trusted judge and the untrusted runner (one work folder per test):
//   task.json    written by the judge: the test, the track, the input mesh file and the
//                operations to run, each addressed by its endpoints' positions;
//   result.json  written by the runner: one outcome per operation run, and the name of
//                the raw dump of the resulting mesh (raw_dump.h).
// The judge parses result.json defensively: it comes from a process running student code.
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

#include "mesh/handles.h"

namespace dgp {
class Mesh;
}

namespace dgp::grader {

// The A1 local operations a task can ask for, in the order of track.h.
enum class OpKind { Flip, Split, Collapse, Triangulate, CollapseFace, Dissolve, Extrude };
const char* to_string(OpKind op);      // "flip", "split", ..., as in `dgp apply`
const char* function_name(OpKind op);  // "flip_edge", "split_edge", ...
bool takes_face(OpKind op);            // triangulate, collapse_face, extrude
// \throw InvalidInput for an unknown name.
OpKind op_kind_named(std::string_view name);

// One operation. An edge operation runs on the edge joining the vertices at `from` and
// `to`; a face operation runs on the face left of the halfedge from -> to, which the runner
// first makes that face's halfedge (so triangulate's fan corner is the same on every
// track). Extrude then moves the new ring by `offset`, so no two vertices coincide.
// Before addressing the operation, the runner makes each listed halfedge (from -> to) the
// stored halfedge of its origin vertex, its face or its edge, so a test can choose which
// handles touch the operated element (catalog "handle choice" rounds).
struct HandleChoice {
  ElementKind kind = ElementKind::Vertex;  // Vertex, Face or Edge
  glm::dvec3 from{0.0};
  glm::dvec3 to{0.0};
  bool operator==(const HandleChoice&) const = default;
};

struct OperationSpec {
  OpKind op = OpKind::Flip;
  glm::dvec3 from{0.0};
  glm::dvec3 to{0.0};
  glm::dvec3 offset{0.0};
  std::vector<HandleChoice> handles;  // applied first, in order
  bool operator==(const OperationSpec&) const = default;
};
// "split the edge between (0.5, 0, 0) and (1, 0.25, 0)"; "triangulate the face left of ...";
// with handle choices, "..., after making (0, 0, 0) -> (1, 0, 0) the halfedge of its vertex".
std::string describe(const OperationSpec& op);

enum class OutcomeStatus { Returned, Refused, Threw, NotImplemented, Stopped };
const char* to_string(OutcomeStatus status);  // "returned", "refused", "threw", ...

// A6: one query the runner answers with the track's query functions (assignment/queries.h).
// Triangle: closest_point_on_triangle(p, a, b, c); Mesh: closest_point_on_mesh(input, p);
// Bvh: closest_point_bvh(input, bvh, p) with the runner's one build_bvh(input); BuildBvh:
// that build alone (its nodes are reported); Ray: ray_triangle_intersect(p, d, a, b, c);
// BadInput: closest_point_on_triangle with a NaN coordinate (must throw InvalidInput).
// Nothing is timed here: the judge times whole runs from outside (timing.h).
enum class QueryKind { Triangle, Mesh, Bvh, BuildBvh, Ray, BadInput };
const char* to_string(QueryKind kind);  // "triangle", "mesh", ...
struct QueryItem {
  QueryKind kind = QueryKind::Triangle;
  glm::dvec3 p{0.0}, d{0.0}, a{0.0}, b{0.0}, c{0.0};
  bool operator==(const QueryItem&) const = default;
};
// "the closest point to (..) on triangle (..), (..), (..)", "the ray from (..) along (..) ..."
std::string describe(const QueryItem& item);

// The runner's answer to one QueryItem.
struct QueryAnswer {
  OutcomeStatus status = OutcomeStatus::Returned;  // Returned, Threw, NotImplemented, Stopped
  bool invalid_input = false;                      // Threw: a dgp::InvalidInput
  glm::dvec3 point{0.0};
  double distance = 0;
  Index face = kNoIndex;
  bool hit = false;  // Ray
  double t = 0, u = 0, v = 0;
  std::string message;
  bool operator==(const QueryAnswer&) const = default;
};

// The student's BVH as reported: per node its box (min, max), then left, right, first,
// count; `faces` as built.
struct ReportedBvh {
  std::vector<std::array<double, 6>> boxes;
  std::vector<std::array<Index, 4>> links;
  std::vector<Index> faces;
  bool operator==(const ReportedBvh&) const = default;
};

struct Task {
  std::string test;                 // catalog id, for messages
  std::string track = "student";    // whose functions run
  std::string local_ops_track;      // whose local operations Ops calls; "" = track
  bool checked = true;              // Ops validates after each operation (and refusals)
  std::string input = "input.obj";  // relative to the task's folder
  double locate_tolerance = 1e-9;   // absolute distance for finding a vertex by position
  std::vector<OperationSpec> operations;
  std::string mesh = "result.raw";  // where the runner dumps the resulting mesh
  std::vector<QueryItem> queries;   // A6 tasks: answered instead of operations
  bool operator==(const Task&) const = default;
};

// The element an operation returned, with the positions that identify it (a vertex's
// position, an edge's two endpoints, a face's corners), read when it was returned.
struct ReturnedElement {
  ElementKind kind = ElementKind::Vertex;
  Index index = kNoIndex;
  std::vector<glm::dvec3> positions;
  bool operator==(const ReturnedElement&) const = default;
};

struct Outcome {
  OutcomeStatus status = OutcomeStatus::Returned;
  std::optional<ReturnedElement> element;  // when Returned
  std::string message;                     // what threw, or why the runner stopped
  bool operator==(const Outcome&) const = default;
};

// What the runner reports: outcomes in order; it stops after the first outcome that is
// neither Returned nor Refused.
struct RunResult {
  std::vector<Outcome> outcomes;
  std::string mesh = "result.raw";
  std::vector<QueryAnswer> answers;  // A6: one per query, in order
  std::optional<ReportedBvh> bvh;    // A6: the BVH built, when a query built one
  bool operator==(const RunResult&) const = default;
};

// \throw IOError naming the file.
void write_task(const Task& task, const std::filesystem::path& path);
// \throw IOError naming the file and what is wrong (unparsable, a missing or mistyped field).
Task read_task(const std::filesystem::path& path);

void write_result(const RunResult& result, const std::filesystem::path& path);
// Reads a result written by untrusted code: at most `max_outcomes` outcomes, messages
// truncated, files over 16 MiB refused, JSON nested at most kMaxJsonDepth deep, every
// field type-checked, a mesh name that is a plain file name. \throw IOError naming the
// file and the first problem.
RunResult read_result(const std::filesystem::path& path, std::size_t max_outcomes);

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
ResultBundle decode_result_bundle(std::string_view bytes, std::size_t max_outcomes,
                                  const std::string& name = "the runner's result");

// What a correct runner can send for a test on `input` with `items` operations or queries,
// with a wide margin: a real result is kilobytes. The raw dump takes 28 to 32 bytes per
// element and each operation adds a few elements; a BVH node and an outcome are far
// below their allowance. Anything larger is refused unread.
std::size_t result_bundle_limit(const Mesh& input, std::size_t items);

}  // namespace dgp::grader
