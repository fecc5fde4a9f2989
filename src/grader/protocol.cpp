#include "grader/protocol.h"

#include "mesh/mesh.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "grader/protocol_json.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

struct OpName {
  OpKind op;
  const char* name;
  const char* function;
  bool face;
};
constexpr std::array<OpName, 7> kOps = {
    {{OpKind::Flip, "flip", "flip_edge", false},
     {OpKind::Split, "split", "split_edge", false},
     {OpKind::Collapse, "collapse", "collapse_edge", false},
     {OpKind::Triangulate, "triangulate", "triangulate_face", true},
     {OpKind::CollapseFace, "collapse_face", "collapse_face", true},
     {OpKind::Dissolve, "dissolve", "dissolve_edge", false},
     {OpKind::Extrude, "extrude", "extrude_face", true}}};

constexpr std::array<const char*, 5> kStatuses = {"returned", "refused", "threw", "not_implemented",
                                                  "stopped"};
constexpr std::size_t kMaxResultBytes = std::size_t{16} << 20;

std::string format_point(const glm::dvec3& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return out.str();
}

// Refuses JSON nested deeper than kMaxJsonDepth, counting brackets outside strings. A
// malformed text that passes is then refused by the parser.
void check_depth(std::string_view text, const std::string& name) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;  // an escaped character, perhaps a quote
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw IOError(name, "", "nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

json parse_json_text(std::string_view text, const std::string& name) {
  check_depth(text, name);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw IOError(name, "", "is not valid JSON");
  if (!j.is_object()) throw IOError(name, "", "is not a JSON object");
  return j;
}

json read_json_file(const std::filesystem::path& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IOError(path.string(), "", "cannot be opened");
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw IOError(path.string(), "", "cannot be read");
  if (size > max_bytes) {
    throw IOError(path.string(), "",
                  "is " + std::to_string(size) + " bytes, more than the " +
                      std::to_string(max_bytes) + " allowed");
  }
  std::string text(size, '\0');
  in.read(text.data(), std::streamsize(size));
  return parse_json_text(text, path.string());
}

bool is_plain_name(const std::string& name);

json result_json(const RunResult& result) {
  json outcomes = json::array();
  for (const Outcome& outcome : result.outcomes) outcomes.push_back(to_json(outcome));
  json j = {{"outcomes", outcomes}, {"mesh", result.mesh}};
  answers_to_json(result, j);
  return j;
}

RunResult result_from_json(const json& j, std::size_t max_outcomes, const std::string& name) {
  try {
    RunResult result;
    const json& outcomes = member(j, "outcomes");
    if (!outcomes.is_array()) throw InvalidInput("'outcomes' is not an array");
    if (outcomes.size() > max_outcomes)
      throw InvalidInput("more outcomes (" + std::to_string(outcomes.size()) +
                         ") than operations (" + std::to_string(max_outcomes) + ")");
    for (const json& outcome : outcomes) result.outcomes.push_back(outcome_from_json(outcome));
    result.mesh = member(j, "mesh").get<std::string>();
    if (!is_plain_name(result.mesh)) throw InvalidInput("'mesh' is not a plain file name");
    answers_from_json(j, max_outcomes, result);
    return result;
  } catch (const std::exception& error) {
    throw IOError(name, "", std::string("garbled result: ") + error.what());
  }
}

constexpr char kBundleMagic[8] = {'D', 'G', 'P', 'R', 'E', 'S', '0', '1'};

void put_size(std::string& out, std::uint64_t size) {
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
}

// The next size field of a bundle, checked against what is left. \throw IOError.
std::uint64_t take_size(std::string_view& rest, const std::string& name, const char* what) {
  std::uint64_t size = 0;
  if (rest.size() < sizeof size) throw IOError(name, "", std::string("is cut before ") + what);
  std::memcpy(&size, rest.data(), sizeof size);
  rest.remove_prefix(sizeof size);
  if (size > rest.size())
    throw IOError(name, "",
                  std::string("announces a ") + what + " of " + std::to_string(size) +
                      " bytes but holds " + std::to_string(rest.size()));
  return size;
}

void write_json_file(const json& j, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << j.dump(1) << '\n';
  if (!out) throw IOError(path.string(), "", "cannot be written");
}

// A plain file name inside the task folder: no separator, not "." or "..".
bool is_plain_name(const std::string& name) {
  return !name.empty() && name.size() < 256 && name.find('/') == std::string::npos && name != "." &&
         name != ".." && name.find('\0') == std::string::npos;
}

ReturnedElement element_from_json(const json& j) {
  if (!j.is_object()) throw InvalidInput("element: not an object");
  ReturnedElement element;
  const std::string kind = member(j, "kind").get<std::string>();
  bool known = false;
  for (ElementKind k : {ElementKind::Vertex, ElementKind::Edge, ElementKind::Face}) {
    if (kind == kind_name(k)) element.kind = k, known = true;
  }
  if (!known) throw InvalidInput("element: unknown kind '" + kind.substr(0, 40) + "'");
  const json& index = member(j, "index");
  if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= kErased)
    throw InvalidInput("element: index is not a valid element index");
  element.index = Index(index.get<std::uint64_t>());
  const json& positions = member(j, "positions");
  if (!positions.is_array() || positions.size() > 1000)
    throw InvalidInput("element: positions is not an array of at most 1000 points");
  for (const json& p : positions) element.positions.push_back(position_from_json(p, "positions"));
  return element;
}

}  // namespace

const char* to_string(OpKind op) { return kOps[std::size_t(op)].name; }
const char* function_name(OpKind op) { return kOps[std::size_t(op)].function; }
bool takes_face(OpKind op) { return kOps[std::size_t(op)].face; }

OpKind op_kind_named(std::string_view name) {
  for (const OpName& entry : kOps) {
    if (name == entry.name) return entry.op;
  }
  throw InvalidInput("op_kind_named: unknown operation '" + std::string(name.substr(0, 40)) + "'");
}

namespace {

std::string describe_call(const OperationSpec& op) {
  const std::string ends = format_point(op.from) + " and " + format_point(op.to);
  switch (op.op) {
    case OpKind::Flip: return "flip the edge between " + ends;
    case OpKind::Split: return "split the edge between " + ends;
    case OpKind::Collapse: return "collapse the edge between " + ends;
    case OpKind::Dissolve: return "dissolve the edge between " + ends;
    case OpKind::Triangulate:
      return "triangulate the face left of " + ends + ", fanned from the first";
    case OpKind::CollapseFace: return "collapse the face left of " + ends;
    case OpKind::Extrude: return "extrude the face left of " + ends;
  }
  return "?";
}

const char* handle_owner(ElementKind kind) {
  switch (kind) {
    case ElementKind::Vertex: return "its origin";
    case ElementKind::Face: return "its face";
    default: return "its edge";
  }
}

json handle_to_json(const HandleChoice& choice) {
  return {{"kind", kind_name(choice.kind)}, {"from", to_json(choice.from)}, {"to", to_json(choice.to)}};
}

HandleChoice handle_from_json(const json& j) {
  HandleChoice choice;
  const std::string kind = member(j, "kind").get<std::string>();
  if (kind == kind_name(ElementKind::Vertex)) choice.kind = ElementKind::Vertex;
  else if (kind == kind_name(ElementKind::Face)) choice.kind = ElementKind::Face;
  else if (kind == kind_name(ElementKind::Edge)) choice.kind = ElementKind::Edge;
  else throw InvalidInput("handles: unknown kind '" + kind.substr(0, 40) + "'");
  choice.from = position_from_json(member(j, "from"), "handles");
  choice.to = position_from_json(member(j, "to"), "handles");
  return choice;
}

}  // namespace

std::string describe(const OperationSpec& op) {
  std::string text = describe_call(op);
  for (std::size_t k = 0; k < op.handles.size(); ++k) {
    const HandleChoice& choice = op.handles[k];
    text += (k == 0 ? ", after making " : ", ") + format_point(choice.from) + " -> " +
            format_point(choice.to) + " the halfedge of " + handle_owner(choice.kind);
  }
  return text;
}

const char* to_string(OutcomeStatus status) { return kStatuses[std::size_t(status)]; }

const json& member(const json& j, const char* key) {
  if (!j.is_object()) throw InvalidInput(std::string("expected an object holding '") + key + "'");
  const auto it = j.find(key);
  if (it == j.end()) throw InvalidInput(std::string("missing field '") + key + "'");
  return *it;
}

json to_json(const glm::dvec3& p) { return json::array({p.x, p.y, p.z}); }

glm::dvec3 position_from_json(const json& j, const char* field) {
  if (!j.is_array() || j.size() != 3)
    throw InvalidInput(std::string(field) + ": a position is not an array of 3 numbers");
  glm::dvec3 p;
  for (int k = 0; k < 3; ++k) {
    if (!j[std::size_t(k)].is_number()) throw InvalidInput(std::string(field) + ": not a number");
    p[k] = j[std::size_t(k)].get<double>();
    if (!std::isfinite(p[k])) throw InvalidInput(std::string(field) + ": not finite");
  }
  return p;
}

json to_json(const OperationSpec& op) {
  json j = {{"op", to_string(op.op)}, {"from", to_json(op.from)}, {"to", to_json(op.to)}};
  if (op.offset != glm::dvec3(0.0)) j["offset"] = to_json(op.offset);
  if (!op.handles.empty()) {
    json handles = json::array();
    for (const HandleChoice& choice : op.handles) handles.push_back(handle_to_json(choice));
    j["handles"] = handles;
  }
  return j;
}

OperationSpec operation_from_json(const json& j) {
  OperationSpec op;
  op.op = op_kind_named(member(j, "op").get<std::string>());
  op.from = position_from_json(member(j, "from"), "from");
  op.to = position_from_json(member(j, "to"), "to");
  if (j.contains("offset")) op.offset = position_from_json(j["offset"], "offset");
  if (j.contains("handles")) {
    const json& handles = j["handles"];
    if (!handles.is_array() || handles.size() > 1000)
      throw InvalidInput("handles: not an array of at most 1000 choices");
    for (const json& choice : handles) op.handles.push_back(handle_from_json(choice));
  }
  return op;
}

json to_json(const Outcome& outcome) {
  json j = {{"status", to_string(outcome.status)}};
  if (outcome.element) {
    json positions = json::array();
    for (const glm::dvec3& p : outcome.element->positions) positions.push_back(to_json(p));
    j["element"] = {{"kind", kind_name(outcome.element->kind)},
                    {"index", outcome.element->index},
                    {"positions", positions}};
  }
  if (!outcome.message.empty()) j["message"] = outcome.message;
  return j;
}

Outcome outcome_from_json(const json& j, std::size_t max_message) {
  Outcome outcome;
  const std::string status = member(j, "status").get<std::string>();
  bool known = false;
  for (std::size_t k = 0; k < kStatuses.size(); ++k) {
    if (status == kStatuses[k]) outcome.status = OutcomeStatus(k), known = true;
  }
  if (!known) throw InvalidInput("unknown status '" + status.substr(0, 40) + "'");
  if (j.contains("element")) outcome.element = element_from_json(j["element"]);
  if (outcome.status == OutcomeStatus::Returned && !outcome.element)
    throw InvalidInput("a 'returned' outcome without its element");
  if (j.contains("message"))
    outcome.message = j["message"].get<std::string>().substr(0, max_message);
  return outcome;
}

void write_task(const Task& task, const std::filesystem::path& path) {
  json operations = json::array();
  for (const OperationSpec& op : task.operations) operations.push_back(to_json(op));
  const json j = {{"test", task.test},
                  {"track", task.track},
                  {"local_ops_track", task.local_ops_track},
                  {"checked", task.checked},
                  {"input", task.input},
                  {"locate_tolerance", task.locate_tolerance},
                  {"operations", operations},
                  {"mesh", task.mesh}};
  json with_queries = j;
  if (!task.queries.empty()) with_queries["queries"] = queries_to_json(task.queries);
  write_json_file(with_queries, path);
}

Task read_task(const std::filesystem::path& path) {
  const json j = read_json_file(path, std::size_t{64} << 20);
  try {
    Task task;
    task.test = member(j, "test").get<std::string>();
    task.track = member(j, "track").get<std::string>();
    task.local_ops_track = member(j, "local_ops_track").get<std::string>();
    task.checked = member(j, "checked").get<bool>();
    task.input = member(j, "input").get<std::string>();
    task.locate_tolerance = member(j, "locate_tolerance").get<double>();
    for (const json& op : member(j, "operations"))
      task.operations.push_back(operation_from_json(op));
    task.mesh = member(j, "mesh").get<std::string>();
    if (j.contains("queries")) task.queries = queries_from_json(j["queries"]);
    if (!is_plain_name(task.input) || !is_plain_name(task.mesh))
      throw InvalidInput("input and mesh must be plain file names");
    return task;
  } catch (const std::exception& error) {  // nlohmann's type_error, or ours
    throw IOError(path.string(), "", error.what());
  }
}

void write_result(const RunResult& result, const std::filesystem::path& path) {
  write_json_file(result_json(result), path);
}

RunResult read_result(const std::filesystem::path& path, std::size_t max_outcomes) {
  return result_from_json(read_json_file(path, kMaxResultBytes), max_outcomes, path.string());
}

std::string encode_result_bundle(const RunResult& result, const std::string& raw_dump) {
  // Invalid UTF-8 in a student's message is replaced, not a reason to send nothing.
  const std::string text = result_json(result).dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out(kBundleMagic, sizeof kBundleMagic);
  put_size(out, text.size());
  out += text;
  put_size(out, raw_dump.size());
  out += raw_dump;
  return out;
}

ResultBundle decode_result_bundle(std::string_view bytes, std::size_t max_outcomes,
                                  const std::string& name) {
  if (bytes.empty()) throw IOError(name, "", "is empty (the runner sent nothing)");
  if (bytes.size() < sizeof kBundleMagic ||
      std::memcmp(bytes.data(), kBundleMagic, sizeof kBundleMagic) != 0)
    throw IOError(name, "", "is not a result bundle (bad magic)");
  std::string_view rest = bytes.substr(sizeof kBundleMagic);
  const std::uint64_t text_size = take_size(rest, name, "result text");
  const std::string_view text = rest.substr(0, text_size);
  rest.remove_prefix(text_size);
  const std::uint64_t dump_size = take_size(rest, name, "raw dump");
  if (dump_size != rest.size())
    throw IOError(name, "", std::to_string(rest.size() - dump_size) + " bytes after the raw dump");
  ResultBundle bundle;
  bundle.result = result_from_json(parse_json_text(text, name), max_outcomes, name);
  bundle.raw_dump = std::string(rest);
  return bundle;
}

std::size_t result_bundle_limit(const Mesh& input, std::size_t items) {
  const std::size_t elements = input.vertex_slots() + input.edge_slots() + input.face_slots();
  return (std::size_t{1} << 20) + 256 * elements + (std::size_t{16} << 10) * items;
}

}  // namespace dgp::grader
