// Gradescope's results.json: the schema read back, the build-failed case, hostile output,
// and the atomic write.
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include "grader/report.h"
#include "mesh/errors.h"
#include "report_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json written_json(const GradeReport& report, const fs::path& dir) {
  const fs::path path = dir / "results.json";
  write_results_json(report, path);
  return json::parse(read_text(path));
}

// Gradescope's autograder specification: the keys and types it reads.
void check_schema(const json& results) {
  REQUIRE(results.is_object());
  REQUIRE(results.contains("score"));
  CHECK(results["score"].is_number());
  CHECK(results["output"].is_string());
  REQUIRE(results["tests"].is_array());
  const std::set<std::string> visibilities = {"visible", "hidden", "after_due_date",
                                              "after_published"};
  for (const json& test : results["tests"]) {
    INFO(test.dump());
    for (const char* key : {"name", "number", "output", "status", "visibility"})
      CHECK(test[key].is_string());
    CHECK(test["score"].is_number());
    CHECK(test["max_score"].is_number());
    const std::string status = test["status"];
    CHECK((status == "passed" || status == "failed"));
    CHECK(visibilities.count(test["visibility"].get<std::string>()) == 1);
  }
}

// Names of the files in `dir`.
std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

}  // namespace

TEST_CASE("results.json: Gradescope's schema, every test in order", "[report]") {
  const fs::path dir = scratch_dir("report-json");
  const json results = written_json(sample_report(), dir);
  check_schema(results);
  CHECK(results["score"].get<double>() == Approx(8.5));
  REQUIRE(results["tests"].size() == 5);
  const json& split = results["tests"][3];
  CHECK(split["number"] == "A1.split.random");
  CHECK(split["name"] == "A1.split.random title");
  CHECK(split["score"].get<double>() == Approx(3.5));
  CHECK(split["max_score"].get<double>() == Approx(4));
  CHECK(split["status"] == "failed");
  SECTION("a failed test shows its reason, then its feedback") {
    const std::string output = split["output"];
    CHECK(output.rfind("mesh differs", 0) == 0);
    CHECK(output.find("replay: dgp replay A1.split.random") != std::string::npos);
  }
  SECTION("visibilities as Gradescope spells them") {
    CHECK(results["tests"][0]["visibility"] == "visible");
    CHECK(results["tests"][2]["visibility"] == "hidden");
    CHECK(results["tests"][4]["visibility"] == "after_due_date");
    CHECK(results["tests"][0]["status"] == "passed");
  }
  SECTION("warnings reach the top-level output") {
    CHECK(results["output"].get<std::string>().find("bubblewrap missing") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("results.json: a submission that does not compile still gets a valid file", "[report]") {
  const fs::path dir = scratch_dir("report-json-build");
  const json results = written_json(build_failed_report(), dir);
  check_schema(results);
  CHECK(results["score"].get<double>() == 0);
  CHECK(results["output"].get<std::string>().find("expected ';'") != std::string::npos);
  REQUIRE(results["tests"].size() == 2);
  CHECK(results["tests"][0]["status"] == "failed");
  CHECK(results["tests"][1]["output"] == "did not compile");
  fs::remove_all(dir);
}

TEST_CASE("results.json: any bytes in student output give valid JSON", "[report]") {
  const fs::path dir = scratch_dir("report-json-hostile");
  GradeReport report = sample_report();
  report.tests[3].output = hostile_text();
  report.tests[3].title = hostile_text();
  report.build_output = hostile_text();
  const json results = written_json(report, dir);  // parse() throws on invalid JSON
  check_schema(results);
  const std::string output = results["tests"][3]["output"];
  CHECK(output.find("<script>alert(\"x\" & 'y')</script>") != std::string::npos);
  CHECK(output.find("caf\xc3\xa9 \xe2\x9c\x93") != std::string::npos);
  CHECK(output.find("\xef\xbf\xbd") != std::string::npos);  // invalid bytes replaced
  CHECK(output.find("after NUL") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("results.json: written atomically", "[report]") {
  const fs::path dir = scratch_dir("report-json-atomic");
  SECTION("an existing file is replaced whole and no temporary is left") {
    const fs::path path = dir / "results.json";
    write_results_json(build_failed_report(), path);
    write_results_json(sample_report(), path);
    CHECK(json::parse(read_text(path))["score"].get<double>() == Approx(8.5));
    CHECK(files_in(dir) == std::set<std::string>{"results.json"});
  }
  SECTION("a missing directory throws IOError naming the file") {
    const fs::path path = dir / "no-such-dir" / "results.json";
    try {
      write_results_json(sample_report(), path);
      FAIL("no exception");
    } catch (const dgp::IOError& error) {
      CHECK(error.file() == path.string());
      CHECK(std::string(error.what()).find(path.string()) != std::string::npos);
    }
    CHECK(files_in(dir).empty());
  }
  SECTION("a path that cannot be replaced (a directory) leaves no temporary behind") {
    fs::create_directory(dir / "results.json");
    CHECK_THROWS_AS(write_results_json(sample_report(), dir / "results.json"), dgp::IOError);
    CHECK(files_in(dir) == std::set<std::string>{"results.json"});
    CHECK(fs::is_directory(dir / "results.json"));
  }
  fs::remove_all(dir);
}
