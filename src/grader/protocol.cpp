#include "grader/protocol.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "grader/protocol_json.h"
#include "mesh/errors.h"
#include "mesh/mesh.h"

namespace dgp::grader {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 5> kStatuses = {"returned", "refused", "threw", "not_implemented",
                                                  "stopped"};
constexpr std::size_t kMaxResultBytes = std::size_t{16} << 20;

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

// The framework's members of a task or result; the rest of the object is the part's.
constexpr std::array<const char*, 8> kTaskFields = {"test",    "part",  "track", "local_ops_track",
                                                    "checked", "input", "mesh",  "stopped"};

// `j` without the framework's members: the part's payload.
json payload_of(json j) {
  for (const char* key : kTaskFields) j.erase(key);
  return j;
}

// `payload` with the framework's members set over it.
json with_payload(const json& payload, json framework) {
  json j = payload.is_object() ? payload : json::object();
  for (auto& [key, value] : framework.items()) j[key] = std::move(value);
  return j;
}

json result_json(const RunResult& result) {
  json framework = {{"mesh", result.mesh}};
  if (!result.stopped.empty()) framework["stopped"] = result.stopped;
  return with_payload(result.payload, std::move(framework));
}

RunResult result_from_json(const json& j, const std::string& name) {
  try {
    RunResult result;
    result.mesh = member(j, "mesh").get<std::string>();
    if (!is_plain_name(result.mesh)) throw InvalidInput("'mesh' is not a plain file name");
    if (j.contains("stopped")) result.stopped = j["stopped"].get<std::string>().substr(0, 4000);
    result.payload = payload_of(j);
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

}  // namespace

const char* to_string(OutcomeStatus status) { return kStatuses[std::size_t(status)]; }

OutcomeStatus outcome_status_named(std::string_view name) {
  for (std::size_t k = 0; k < kStatuses.size(); ++k) {
    if (name == kStatuses[k]) return OutcomeStatus(k);
  }
  throw InvalidInput("unknown status '" + std::string(name.substr(0, 40)) + "'");
}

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

void write_task(const Task& task, const std::filesystem::path& path) {
  const json framework = {{"test", task.test},       {"part", task.part},
                          {"track", task.track},     {"local_ops_track", task.local_ops_track},
                          {"checked", task.checked}, {"input", task.input},
                          {"mesh", task.mesh}};
  write_json_file(with_payload(task.payload, framework), path);
}

Task read_task(const std::filesystem::path& path) {
  const json j = read_json_file(path, std::size_t{64} << 20);
  try {
    Task task;
    task.test = member(j, "test").get<std::string>();
    task.part = member(j, "part").get<std::string>();
    task.track = member(j, "track").get<std::string>();
    task.local_ops_track = member(j, "local_ops_track").get<std::string>();
    task.checked = member(j, "checked").get<bool>();
    task.input = member(j, "input").get<std::string>();
    task.mesh = member(j, "mesh").get<std::string>();
    if (!is_plain_name(task.input) || !is_plain_name(task.mesh))
      throw InvalidInput("input and mesh must be plain file names");
    task.payload = payload_of(j);
    return task;
  } catch (const std::exception& error) {  // nlohmann's type_error, or ours
    throw IOError(path.string(), "", error.what());
  }
}

void write_result(const RunResult& result, const std::filesystem::path& path) {
  write_json_file(result_json(result), path);
}

RunResult read_result(const std::filesystem::path& path) {
  return result_from_json(read_json_file(path, kMaxResultBytes), path.string());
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

ResultBundle decode_result_bundle(std::string_view bytes, const std::string& name) {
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
  bundle.result = result_from_json(parse_json_text(text, name), name);
  bundle.raw_dump = std::string(rest);
  return bundle;
}

std::size_t result_bundle_limit(const Mesh& input, std::size_t items) {
  const std::size_t elements = input.vertex_slots() + input.edge_slots() + input.face_slots();
  return (std::size_t{1} << 20) + 256 * elements + (std::size_t{16} << 10) * items;
}

}  // namespace dgp::grader
