#pragma once
// JSON forms of the protocol's pieces, shared by protocol.cpp, the parts' payloads
// (parts/*_protocol.cpp) and the expected-results files (expected.cpp). Every
// from_json_* throws InvalidInput naming the bad field.

#include <nlohmann/json.hpp>

#include "grader/parts/a1_local_ops.h"
#include "grader/protocol.h"

namespace dgp::grader {

nlohmann::json to_json(const glm::dvec3& p);
nlohmann::json to_json(const OperationSpec& op);
nlohmann::json to_json(const Outcome& outcome);

glm::dvec3 position_from_json(const nlohmann::json& j, const char* field);
OperationSpec operation_from_json(const nlohmann::json& j);
// Messages longer than `max_message` characters are cut.
Outcome outcome_from_json(const nlohmann::json& j, std::size_t max_message = 4000);

// The member `key` of object `j`, checked to exist. \throw InvalidInput naming `key`.
const nlohmann::json& member(const nlohmann::json& j, const char* key);

}  // namespace dgp::grader
