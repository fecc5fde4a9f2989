// Part A1's payloads in task.json and result.json (a1_local_ops.h): "locate_tolerance" and
// "operations" of a task, "outcomes" of a result.

#include <array>
#include <sstream>

#include "grader/parts/a1_local_ops.h"
#include "grader/protocol_json.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 5> kStopReasons = {
    "invariant_broken", "cancelled", "budget_exhausted", "bad_result", "outside_ops"};

std::string format_point(const glm::dvec3& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return out.str();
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

OpsStopped::Reason stop_reason_named(const std::string& name) {
  for (std::size_t k = 0; k < kStopReasons.size(); ++k) {
    if (name == kStopReasons[k]) return OpsStopped::Reason(k);
  }
  throw InvalidInput("unknown stop reason '" + name.substr(0, 40) + "'");
}

}  // namespace

const char* to_string(OpsStopped::Reason reason) { return kStopReasons[std::size_t(reason)]; }

LocalOp local_op(std::string_view name) { return &local_operation(name); }

bool takes_face(LocalOp op) { return op->element == kind_name(ElementKind::Face); }

namespace {

// "flip the edge between ...", "collapse the face left of ...": the verb is the name up
// to its first '_'.
std::string describe_call(const OperationSpec& op) {
  const std::string ends = format_point(op.from) + " and " + format_point(op.to);
  const std::string_view name = op.op->name;
  const std::string verb(name.substr(0, name.find('_')));
  if (!takes_face(op.op)) return verb + " the edge between " + ends;
  // Triangulate's fan corner is the halfedge's origin, which the runner makes the face's.
  const bool fan = op.op == local_op("triangulate_face");
  return verb + " the face left of " + ends + (fan ? ", fanned from the first" : "");
}

const char* handle_owner(ElementKind kind) {
  switch (kind) {
    case ElementKind::Vertex: return "its origin";
    case ElementKind::Face: return "its face";
    default: return "its edge";
  }
}

json handle_to_json(const HandleChoice& choice) {
  return {
      {"kind", kind_name(choice.kind)}, {"from", to_json(choice.from)}, {"to", to_json(choice.to)}};
}

HandleChoice handle_from_json(const json& j) {
  HandleChoice choice;
  const std::string kind = member(j, "kind").get<std::string>();
  if (kind == kind_name(ElementKind::Vertex))
    choice.kind = ElementKind::Vertex;
  else if (kind == kind_name(ElementKind::Face))
    choice.kind = ElementKind::Face;
  else if (kind == kind_name(ElementKind::Edge))
    choice.kind = ElementKind::Edge;
  else
    throw InvalidInput("handles: unknown kind '" + kind.substr(0, 40) + "'");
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

json to_json(const OperationSpec& op) {
  json j = {{"op", short_name(*op.op)}, {"from", to_json(op.from)}, {"to", to_json(op.to)}};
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
  op.op = local_op(member(j, "op").get<std::string>());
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
  if (outcome.stop_reason) j["stop_reason"] = to_string(*outcome.stop_reason);
  return j;
}

Outcome outcome_from_json(const json& j, std::size_t max_message) {
  Outcome outcome;
  outcome.status = outcome_status_named(member(j, "status").get<std::string>());
  if (j.contains("stop_reason"))
    outcome.stop_reason = stop_reason_named(j["stop_reason"].get<std::string>());
  if (j.contains("element")) outcome.element = element_from_json(j["element"]);
  if (outcome.status == OutcomeStatus::Returned && !outcome.element)
    throw InvalidInput("a 'returned' outcome without its element");
  if (j.contains("message"))
    outcome.message = j["message"].get<std::string>().substr(0, max_message);
  return outcome;
}

void set_local_ops_task(Task& task, const LocalOpsTask& payload) {
  json operations = json::array();
  for (const OperationSpec& op : payload.operations) operations.push_back(to_json(op));
  task.payload["locate_tolerance"] = payload.locate_tolerance;
  task.payload["operations"] = std::move(operations);
}

LocalOpsTask local_ops_task(const Task& task) {
  LocalOpsTask payload;
  payload.locate_tolerance = member(task.payload, "locate_tolerance").get<double>();
  for (const json& op : member(task.payload, "operations"))
    payload.operations.push_back(operation_from_json(op));
  return payload;
}

void set_local_ops_result(RunResult& result, const LocalOpsResult& payload) {
  json outcomes = json::array();
  for (const Outcome& outcome : payload.outcomes) outcomes.push_back(to_json(outcome));
  result.payload["outcomes"] = std::move(outcomes);
}

LocalOpsResult local_ops_result(const RunResult& result, std::size_t max_outcomes,
                                const std::string& name) {
  LocalOpsResult payload;
  if (!result.stopped.empty()) {
    payload.outcomes.push_back({OutcomeStatus::Stopped, std::nullopt, result.stopped});
    return payload;
  }
  try {
    const json& outcomes = member(result.payload, "outcomes");
    if (!outcomes.is_array()) throw InvalidInput("'outcomes' is not an array");
    if (outcomes.size() > max_outcomes)
      throw InvalidInput("more outcomes (" + std::to_string(outcomes.size()) +
                         ") than operations (" + std::to_string(max_outcomes) + ")");
    for (const json& outcome : outcomes) payload.outcomes.push_back(outcome_from_json(outcome));
  } catch (const std::exception& error) {
    throw IOError(name, "", std::string("garbled result: ") + error.what());
  }
  return payload;
}

}  // namespace dgp::grader
