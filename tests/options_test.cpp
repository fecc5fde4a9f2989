// The options schema: generated from an options struct's list, it reads and writes every
// field, and refuses bad text with a message naming the option and what is allowed.
#include <catch2/catch.hpp>

#include "assignment/subdivision.h"

using namespace dgp;

TEST_CASE("options schema lists every field with its default, in order", "[options]") {
  const auto schema = options_schema<LoopOptions>();
  REQUIRE(schema.size() == 3);
  CHECK(schema[0].spec.name == "levels");
  CHECK(schema[0].spec.type == OptionType::Int);
  CHECK(schema[0].spec.min == 1);
  CHECK(schema[0].spec.max == 6);
  CHECK(schema[0].default_value == "1");
  CHECK(schema[1].spec.name == "weights");
  CHECK(schema[1].spec.type == OptionType::Enum);
  REQUIRE(schema[1].spec.choices.size() == 2);
  CHECK(schema[1].spec.choices[1] == "loop");
  CHECK(schema[1].default_value == "warren");
  CHECK(schema[2].spec.type == OptionType::Bool);
  CHECK(schema[2].default_value == "false");
  for (const auto& option : schema) CHECK_FALSE(option.spec.help.empty());
}

TEST_CASE("set_option parses each type into its field", "[options]") {
  const std::vector<std::string> assignments = {"levels=3", "weights=loop", "fixed_boundary=true"};
  const auto options = make_options<LoopOptions>(assignments);
  CHECK(options.levels == 3);
  CHECK(options.weights == LoopWeights::loop);
  CHECK(options.fixed_boundary);
  CHECK(option_value(options, "weights") == "loop");
  CHECK(option_value(options, "levels") == "3");
  CHECK(make_options<LoopOptions>({}) == LoopOptions{});
}

TEST_CASE("bad option text is refused with the option named", "[options][bad-input]") {
  LoopOptions options;
  auto refused = [&](std::string key, std::string value, std::string wanted) {
    INFO(key << "=" << value);
    REQUIRE_THROWS_AS(set_option(options, key, value), InvalidInput);
    try {
      set_option(options, key, value);
    } catch (const InvalidInput& error) {
      CHECK_THAT(error.what(), Catch::Contains(wanted));
    }
  };
  refused("levels", "0", "between 1 and 6");
  refused("levels", "-2", "between 1 and 6");
  refused("levels", "7", "between 1 and 6");
  refused("levels", "2.5", "whole number");
  refused("levels", "", "whole number");
  refused("levels", "99999999999999999999", "whole number");
  refused("weights", "catmull", "one of warren, loop");
  refused("fixed_boundary", "maybe", "true or false");
  refused("level", "2", "options: levels, weights, fixed_boundary");
  CHECK(options == LoopOptions{});  // nothing was written by a refused value
  REQUIRE_THROWS_AS(split_assignment("levels"), InvalidInput);
  REQUIRE_THROWS_AS(split_assignment("=3"), InvalidInput);
}

TEST_CASE("canonical_value checks a value against its spec and normalises it", "[options]") {
  const auto schema = options_schema<LoopOptions>();
  CHECK(canonical_value(schema[0].spec, "4") == "4");
  CHECK(canonical_value(schema[1].spec, "loop") == "loop");
  CHECK(canonical_value(schema[2].spec, "on") == "true");
  CHECK(canonical_value(schema[2].spec, "0") == "false");
  CHECK_THROWS_WITH(canonical_value(schema[0].spec, "7"),
                    "option levels=7: expected a whole number between 1 and 6");
  CHECK_THROWS_AS(canonical_value(schema[1].spec, "butterfly"), InvalidInput);
  CHECK_THROWS_AS(canonical_value(schema[2].spec, "maybe"), InvalidInput);
}

TEST_CASE("numbers in messages and defaults read as written", "[options]") {
  using options_detail::format_double;
  CHECK(format_double(1000000) == "1000000");
  CHECK(format_double(-3) == "-3");
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(1e300) == "1e+300");
}
