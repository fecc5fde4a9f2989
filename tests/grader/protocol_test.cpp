// The runner <-> judge files: task and result round trips, hostile or garbled result files
// (they come from a process running student code), and the raw mesh dump, which must carry
// a broken mesh back to the judge intact so that its own validator can diagnose it. The
// payload is part A1's (grader/parts/a1_local_ops.h), the part most results carry.

#include "grader/protocol.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "grader/parts/a1_local_ops.h"
#include "grader/raw_dump.h"
#include "mesh/errors.h"
#include "mesh/primitives.h"
#include "mesh/validate.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dgp-protocol-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

Task sample_task() {
  Task task;
  task.test = "A1.flip.interior";
  task.part = kLocalOpsPart;
  task.track = "student";
  task.local_ops_track = "reference";
  LocalOpsTask payload;
  payload.locate_tolerance = 1.5e-7;
  payload.operations = {
      {local_op("flip_edge"),
       {0.1, 0.2, 0.3},
       {1, 2, 3},
       {0, 0, 0},
       {{ElementKind::Edge, {1, 2, 3}, {0.1, 0.2, 0.3}},
        {ElementKind::Vertex, {0.1, 0.2, 0.3}, {1, 2, 3}},
        {ElementKind::Face, {1, 2, 3}, {0.5, 0, 0}}}},
      {local_op("extrude_face"), {0.5, 1.0 / 3.0, 0}, {1, 0, 0}, {0, 0, 0.25}, {}}};
  set_local_ops_task(task, payload);
  return task;
}

LocalOpsResult sample_outcomes() {
  LocalOpsResult result;
  result.outcomes = {{OutcomeStatus::Returned,
                      ReturnedElement{ElementKind::Vertex, 7, {{0.5, 1.0 / 3.0, -2}}}, ""},
                     {OutcomeStatus::Refused, std::nullopt, ""},
                     {OutcomeStatus::Threw, std::nullopt, "op #3 split_edge threw: boom"},
                     {OutcomeStatus::Stopped, std::nullopt, "op #4 flip_edge broke ...",
                      OpsStopped::Reason::InvariantBroken}};
  return result;
}

RunResult sample_result() {
  RunResult result;
  set_local_ops_result(result, sample_outcomes());
  return result;
}

// A result file read as the judge reads it: the framework's fields, then A1's payload.
LocalOpsResult read_outcomes(const fs::path& path, std::size_t most) {
  return local_ops_result(read_result(path), most, path.string());
}

LocalOpsResult decode_outcomes(const std::string& bytes, std::size_t most) {
  return local_ops_result(decode_result_bundle(bytes).result, most);
}

}  // namespace

TEST_CASE("task and result files round trip exactly", "[grader][protocol]") {
  const fs::path task_path = scratch("task.json"), result_path = scratch("result.json");
  write_task(sample_task(), task_path);
  CHECK(read_task(task_path) == sample_task());  // positions too: JSON doubles round trip
  CHECK(local_ops_task(read_task(task_path)) == local_ops_task(sample_task()));
  write_result(sample_result(), result_path);
  CHECK(read_result(result_path) == sample_result());
  CHECK(read_outcomes(result_path, 4) == sample_outcomes());  // the stop reason too
}

TEST_CASE("a garbled or hostile result file is refused, naming the file", "[grader][protocol]") {
  const fs::path path = scratch("hostile.json");
  const std::string ok_outcome = R"({"status":"refused"})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty file", ""},
      {"not JSON", "{\"outcomes\": [ {\"status\""},
      {"an array", "[1, 2]"},
      {"no outcomes", R"({"mesh":"result.raw"})"},
      {"outcomes not an array", R"({"outcomes":{},"mesh":"result.raw"})"},
      {"more outcomes than operations", R"({"outcomes":[)" + ok_outcome + "," + ok_outcome + "," +
                                            ok_outcome + R"(],"mesh":"result.raw"})"},
      {"unknown status", R"({"outcomes":[{"status":"passed"}],"mesh":"result.raw"})"},
      {"returned without element", R"({"outcomes":[{"status":"returned"}],"mesh":"result.raw"})"},
      {"negative index",
       R"({"outcomes":[{"status":"returned","element":{"kind":"vertex","index":-1,"positions":[]}}],"mesh":"r"})"},
      {"string index",
       R"({"outcomes":[{"status":"returned","element":{"kind":"vertex","index":"7","positions":[]}}],"mesh":"r"})"},
      {"unknown kind",
       R"({"outcomes":[{"status":"returned","element":{"kind":"cell","index":1,"positions":[]}}],"mesh":"r"})"},
      {"two coordinates",
       R"({"outcomes":[{"status":"returned","element":{"kind":"vertex","index":1,"positions":[[1,2]]}}],"mesh":"r"})"},
      {"infinite coordinate",
       R"({"outcomes":[{"status":"returned","element":{"kind":"vertex","index":1,"positions":[[1,2,1e999]]}}],"mesh":"r"})"},
      {"message not a string",
       R"({"outcomes":[{"status":"threw","message":42}],"mesh":"result.raw"})"},
      {"mesh outside the folder", R"({"outcomes":[],"mesh":"../../etc/passwd"})"},
      {"mesh not a string", R"({"outcomes":[],"mesh":7})"},
      {"unknown stop reason",
       R"({"outcomes":[{"status":"stopped","stop_reason":"tired"}],"mesh":"result.raw"})"},
      {"stop reason not a string",
       R"({"outcomes":[{"status":"stopped","stop_reason":0}],"mesh":"result.raw"})"},
      {"stopped not a string", R"({"outcomes":[],"mesh":"result.raw","stopped":1})"},
  };
  for (const auto& [name, text] : cases) {
    INFO(name);
    write_text(path, text);
    try {
      read_outcomes(path, 2);
      FAIL("accepted");
    } catch (const IOError& error) {
      CHECK(std::string(error.what()).find(path.string()) != std::string::npos);
    }
  }
}

TEST_CASE("a result file larger than the cap is refused without reading it", "[grader][protocol]") {
  const fs::path path = scratch("huge.json");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "{\"outcomes\":[],\"mesh\":\"r\",\"pad\":\"";
    const std::string chunk(1 << 20, 'x');
    for (int k = 0; k < 17; ++k) out << chunk;
    out << "\"}";
  }
  CHECK_THROWS_AS(read_result(path), IOError);
  fs::remove(path);
}

TEST_CASE("a result bundle round trips; a cut, padded or deep one is refused",
          "[grader][protocol]") {
  const Mesh mesh = icosphere(1);
  const std::string raw = raw_dump_bytes(mesh);
  const std::string bundle = encode_result_bundle(sample_result(), raw);
  const ResultBundle back = decode_result_bundle(bundle);
  CHECK(back.result == sample_result());
  CHECK(local_ops_result(back.result, 4) == sample_outcomes());
  CHECK(back.raw_dump == raw);
  CHECK(same_raw_records(raw_dump_from_bytes(back.raw_dump, "dump"), mesh));
  auto refused = [](const std::string& bytes, std::size_t most, const std::string& why) {
    try {
      decode_outcomes(bytes, most);
      FAIL("accepted");
    } catch (const IOError& error) {
      INFO(error.what());
      CHECK(std::string(error.what()).find(why) != std::string::npos);
    }
  };
  refused("", 4, "the runner sent nothing");
  refused("DGPRAW01", 4, "bad magic");
  refused(bundle.substr(0, bundle.size() - 1), 4, "announces a raw dump");
  refused(bundle + "x", 4, "1 bytes after the raw dump");
  refused(bundle.substr(0, 12), 4, "cut before result text");
  refused(bundle, 2, "more outcomes (4) than operations (2)");
  // Depth is checked before parsing: brackets inside strings do not count.
  LocalOpsResult quoted;
  quoted.outcomes = {{OutcomeStatus::Threw, std::nullopt, std::string(100, '[')}};
  RunResult quoted_result;
  set_local_ops_result(quoted_result, quoted);
  CHECK(decode_outcomes(encode_result_bundle(quoted_result, raw), 1) == quoted);
  const std::string deep =
      std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  std::string text = "DGPRES01";
  const std::uint64_t text_size = deep.size(), raw_size = 0;
  text.append(reinterpret_cast<const char*>(&text_size), 8).append(deep);
  text.append(reinterpret_cast<const char*>(&raw_size), 8);
  refused(text, 3, "nests deeper than 16 levels");
}

TEST_CASE("the raw dump carries erased slots and broken records back unchanged",
          "[grader][protocol]") {
  const fs::path path = scratch("mesh.raw");
  SECTION("a valid mesh with garbage") {
    Mesh mesh = grid(3, 3);
    mesh.erase(mesh.face(2));  // deferred erase: the slot stays, marked
    write_raw_dump(mesh, path);
    const Mesh back = read_raw_dump(path);
    CHECK(same_raw_records(mesh, back));
    CHECK(back.n_faces() == mesh.n_faces());
    CHECK(back.face_slots() == mesh.face_slots());
  }
  SECTION("a mesh whose invariants were broken") {
    Mesh mesh = icosphere(1);
    HalfedgeRecord record = mesh.halfedge_record(10);
    record.next = 999999;  // out of range: following it would read past the array
    mesh.restore_halfedge(10, record);
    mesh.restore_vertex(3, 4, mesh.vertex_position(3));  // h4 does not start at v3
    write_raw_dump(mesh, path);
    const Mesh back = read_raw_dump(path);
    CHECK(same_raw_records(mesh, back));
    const ValidationReport report = validate(back);
    REQUIRE_FALSE(report.ok());
    CHECK(report.summary() == validate(mesh).summary());
    bool names_range = false;
    for (const Violation& v : report.violations)
      names_range |= v.invariant == Invariant::IndexRange;
    CHECK(names_range);
  }
}

TEST_CASE("a garbled raw dump is refused before anything is allocated", "[grader][protocol]") {
  const fs::path good = scratch("good.raw"), bad = scratch("bad.raw");
  write_raw_dump(tetrahedron(), good);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto with_count = [&](int slot, std::uint64_t value) {
    std::string copy = bytes;
    std::memcpy(copy.data() + 8 + 8 * slot, &value, 8);
    return copy;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing", ""},
      {"truncated", bytes.substr(0, bytes.size() - 3)},
      {"one byte more", bytes + "x"},
      {"bad magic", "XGPRAW01" + bytes.substr(8)},
      {"header only", bytes.substr(0, 20)},
      {"huge vertex count", with_count(0, std::uint64_t{1} << 60)},
      {"huge edge count", with_count(1, ~std::uint64_t{0})},
      {"face count off by one", with_count(2, 5)},
  };
  for (const auto& [name, text] : cases) {
    INFO(name);
    if (name == "missing") {
      fs::remove(bad);
    } else {
      write_text(bad, text);
    }
    CHECK_THROWS_AS(read_raw_dump(bad), IOError);
  }
}

TEST_CASE("first_raw_difference names the first changed record", "[grader][protocol]") {
  const Mesh before = grid(2, 2);
  Mesh after = before;
  CHECK(first_raw_difference(before, after).empty());
  HalfedgeRecord record = after.halfedge_record(5);
  record.next = 7;
  after.restore_halfedge(5, record);
  CHECK(first_raw_difference(before, after).find("h5's next changed") != std::string::npos);
  Mesh grown = before;
  grown.new_vertex({9, 9, 9});
  CHECK(first_raw_difference(before, grown) == "the mesh has 1 more vertex slots");
}

}  // namespace dgp::grader
