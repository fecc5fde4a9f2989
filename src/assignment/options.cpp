#include "assignment/options.h"

#include <cmath>

namespace dgp::options_detail {
namespace {

[[noreturn]] void refuse(const OptionSpec& spec, std::string_view text, const std::string& wanted) {
  throw InvalidInput("option " + std::string(spec.name) + "=" + std::string(text) + ": " + wanted);
}

std::string range(const OptionSpec& spec) {
  return "between " + format_double(spec.min) + " and " + format_double(spec.max);
}

}  // namespace

int parse_int(const OptionSpec& spec, std::string_view text) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    refuse(spec, text, "expected a whole number " + range(spec));
  if (static_cast<double>(value) < spec.min || static_cast<double>(value) > spec.max)
    refuse(spec, text, "expected a whole number " + range(spec));
  return static_cast<int>(value);
}

double parse_double(const OptionSpec& spec, std::string_view text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    refuse(spec, text, "expected a number " + range(spec));
  if (value < spec.min || value > spec.max) refuse(spec, text, "expected a number " + range(spec));
  return value;
}

bool parse_bool(const OptionSpec& spec, std::string_view text) {
  for (std::string_view yes : {"true", "1", "yes", "on"})
    if (text == yes) return true;
  for (std::string_view no : {"false", "0", "no", "off"})
    if (text == no) return false;
  refuse(spec, text, "expected true or false");
}

std::size_t parse_choice(const OptionSpec& spec, std::string_view text) {
  std::string names;
  for (std::size_t i = 0; i < spec.choices.size(); ++i) {
    if (spec.choices[i] == text) return i;
    names += (i ? ", " : "") + std::string(spec.choices[i]);
  }
  refuse(spec, text, "expected one of " + names);
}

std::string format_double(double value) {
  // Whole numbers in full ("1000000", not to_chars' shortest "1e+06"): ranges read better.
  if (value == std::trunc(value) && std::abs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

}  // namespace dgp::options_detail

namespace dgp {

std::string canonical_value(const OptionSpec& spec, std::string_view text) {
  using namespace options_detail;
  switch (spec.type) {
    case OptionType::Int: return std::to_string(parse_int(spec, text));
    case OptionType::Double: return format_double(parse_double(spec, text));
    case OptionType::Bool: return parse_bool(spec, text) ? "true" : "false";
    case OptionType::Enum: return std::string(spec.choices[parse_choice(spec, text)]);
  }
  return std::string(text);
}

std::pair<std::string_view, std::string_view> split_assignment(std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw InvalidInput("expected key=value, got '" + std::string(assignment) + "'");
  return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

}  // namespace dgp
