// JUnit XML: well-formed (checked by expat) whatever the student printed, and the
// structure CI systems read.
#include <expat.h>
#include <filesystem>
#include <map>
#include <vector>

#include <catch2/catch.hpp>

#include "grader/report.h"
#include "report_fixtures.h"

using namespace dgp::grader;
using namespace dgp::grader::testing;
namespace fs = std::filesystem;

namespace {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  int depth = 0;
};

// The document's elements in document order, as a conforming parser decodes them; the
// parse error and its line when it is not well-formed.
struct Parsed {
  std::vector<Element> elements;
  std::vector<std::size_t> open;  // indices of the elements being read
  std::string error;
};

void on_start(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto& parsed = *static_cast<Parsed*>(data);
  Element element{name, {}, {}, int(parsed.open.size())};
  for (int i = 0; attributes[i]; i += 2) element.attributes[attributes[i]] = attributes[i + 1];
  parsed.open.push_back(parsed.elements.size());
  parsed.elements.push_back(std::move(element));
}
void on_end(void* data, const XML_Char*) { static_cast<Parsed*>(data)->open.pop_back(); }
void on_text(void* data, const XML_Char* text, int length) {
  auto& parsed = *static_cast<Parsed*>(data);
  if (!parsed.open.empty()) parsed.elements[parsed.open.back()].text.append(text, length);
}

Parsed parse_xml(const std::string& text) {
  Parsed parsed;
  XML_Parser parser = XML_ParserCreate(nullptr);
  XML_SetUserData(parser, &parsed);
  XML_SetElementHandler(parser, on_start, on_end);
  XML_SetCharacterDataHandler(parser, on_text);
  if (XML_Parse(parser, text.data(), int(text.size()), 1) == XML_STATUS_ERROR) {
    parsed.error = std::string(XML_ErrorString(XML_GetErrorCode(parser))) + " at line " +
                   std::to_string(XML_GetCurrentLineNumber(parser));
  }
  XML_ParserFree(parser);
  return parsed;
}

Parsed junit_of(const GradeReport& report) {
  const fs::path dir = scratch_dir("report-junit");
  write_junit(report, dir / "junit.xml");
  const std::string text = read_text(dir / "junit.xml");
  fs::remove_all(dir);
  Parsed parsed = parse_xml(text);
  INFO(text);
  REQUIRE(parsed.error.empty());
  return parsed;
}

std::vector<const Element*> named(const Parsed& parsed, const std::string& name) {
  std::vector<const Element*> out;
  for (const Element& element : parsed.elements)
    if (element.name == name) out.push_back(&element);
  return out;
}

}  // namespace

TEST_CASE("junit: one testsuite per assignment, one testcase per test", "[report]") {
  const Parsed parsed = junit_of(sample_report());
  REQUIRE(!parsed.elements.empty());
  const Element& root = parsed.elements.front();
  CHECK(root.name == "testsuites");
  CHECK(root.attributes.at("tests") == "5");
  CHECK(root.attributes.at("failures") == "3");
  const auto suites = named(parsed, "testsuite");
  REQUIRE(suites.size() == 2);
  CHECK(suites[0]->attributes.at("name") == "A1");
  CHECK(suites[0]->attributes.at("tests") == "4");
  CHECK(suites[0]->attributes.at("failures") == "2");
  CHECK(suites[1]->attributes.at("name") == "A2");
  const auto cases = named(parsed, "testcase");
  REQUIRE(cases.size() == 5);
  CHECK(cases[3]->attributes.at("name") == "A1.split.random");
  CHECK(cases[3]->attributes.at("classname") == "A1");
  CHECK(cases[3]->attributes.at("time") == "0.250");
  SECTION("a failure carries the reason and the feedback") {
    const auto failures = named(parsed, "failure");
    REQUIRE(failures.size() == 3);
    CHECK(failures[0]->attributes.at("message") == "mesh differs");
    CHECK(failures[0]->text.find("replay: dgp replay A1.flip.boundary") != std::string::npos);
  }
}

TEST_CASE("junit: a build failure is reported as failures with the compiler output", "[report]") {
  const Parsed parsed = junit_of(build_failed_report());
  CHECK(named(parsed, "failure").size() == 2);
  const auto errors = named(parsed, "system-err");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]->text.find("expected ';' before '}'") != std::string::npos);
}

TEST_CASE("junit: hostile student output stays well-formed and readable", "[report]") {
  GradeReport report = sample_report();
  report.submission = hostile_text();
  report.tests[2].id = "A1.\"quoted\" <id> & 'more'";
  report.tests[2].reason = hostile_text();
  report.tests[2].output = hostile_text();
  const Parsed parsed = junit_of(report);  // REQUIREs a well-formed document
  const auto failures = named(parsed, "failure");
  REQUIRE(failures.size() == 3);
  const Element& hostile = *failures[0];
  for (const std::string* text : {&hostile.text, &hostile.attributes.at("message")}) {
    INFO(*text);
    CHECK(text->find("<script>alert(\"x\" & 'y')</script> ]]>") != std::string::npos);
    CHECK(text->find("caf\xc3\xa9 \xe2\x9c\x93") != std::string::npos);
    CHECK(text->find("\\x01\\x02\\x1B[31m") != std::string::npos);  // spelled out
    CHECK(text->find("\ttab\r\nnew line") != std::string::npos);    // kept, even in attributes
    CHECK(text->find("\\x00after NUL") != std::string::npos);
  }
  CHECK(named(parsed, "testcase")[2]->attributes.at("name") == "A1.\"quoted\" <id> & 'more'");
}
