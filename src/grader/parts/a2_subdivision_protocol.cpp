// Part A2's payloads (a2_subdivision.h): "function" and "settings" of a task, "outcome" of
// a result.

#include <exception>

#include "grader/parts/a1_local_ops.h"
#include "grader/parts/a2_subdivision.h"
#include "grader/protocol_json.h"
#include "mesh/errors.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxSettings = 16;

OpsStopped::Reason reason_named(const std::string& name) {
  for (OpsStopped::Reason r : {OpsStopped::Reason::InvariantBroken, OpsStopped::Reason::Cancelled,
                               OpsStopped::Reason::BudgetExhausted, OpsStopped::Reason::BadResult,
                               OpsStopped::Reason::OutsideOps})
    if (name == to_string(r)) return r;
  throw InvalidInput("unknown stop reason '" + name.substr(0, 40) + "'");
}

}  // namespace

void set_subdivision_task(Task& task, const SubdivisionTask& payload) {
  task.payload["function"] = payload.function;
  task.payload["settings"] = payload.settings;
}

SubdivisionTask subdivision_task(const Task& task) {
  SubdivisionTask payload;
  const json& function = member(task.payload, "function");
  const json& settings = member(task.payload, "settings");
  if (!function.is_string()) throw InvalidInput("'function' is not a string");
  if (!settings.is_array() || settings.size() > kMaxSettings)
    throw InvalidInput("'settings' is not an array of at most 16 strings");
  payload.function = function.get<std::string>();
  for (const json& s : settings) {
    if (!s.is_string()) throw InvalidInput("a setting is not a string");
    payload.settings.push_back(s.get<std::string>());
  }
  return payload;
}

void set_subdivision_result(RunResult& result, const SubdivisionResult& payload) {
  json j = {{"status", to_string(payload.status)}};
  if (payload.invalid_input) j["invalid_input"] = true;
  if (payload.stop_reason) j["stop_reason"] = to_string(*payload.stop_reason);
  if (!payload.message.empty()) j["message"] = payload.message;
  result.payload["outcome"] = j;
}

SubdivisionResult subdivision_result(const RunResult& result, const std::string& name) {
  SubdivisionResult payload;
  if (!result.stopped.empty()) {
    payload.status = OutcomeStatus::Stopped;
    payload.message = result.stopped.substr(0, 4000);
    return payload;
  }
  try {
    const json& j = member(result.payload, "outcome");
    if (!j.is_object()) throw InvalidInput("'outcome' is not an object");
    const json& status = member(j, "status");
    if (!status.is_string()) throw InvalidInput("'status' is not a string");
    payload.status = outcome_status_named(status.get<std::string>());
    if (payload.status == OutcomeStatus::Refused)
      throw InvalidInput("a scheme cannot be 'refused'");
    const json& invalid = j.value("invalid_input", json(false));
    if (!invalid.is_boolean()) throw InvalidInput("'invalid_input' is not a boolean");
    payload.invalid_input = invalid.get<bool>();
    if (j.contains("stop_reason")) {
      if (!j["stop_reason"].is_string()) throw InvalidInput("'stop_reason' is not a string");
      payload.stop_reason = reason_named(j["stop_reason"].get<std::string>());
    }
    if (j.contains("message")) {
      if (!j["message"].is_string()) throw InvalidInput("'message' is not a string");
      payload.message = j["message"].get<std::string>().substr(0, 4000);
    }
  } catch (const std::exception& error) {
    throw IOError(name, "", std::string("garbled result: ") + error.what());
  }
  return payload;
}

}  // namespace dgp::grader
