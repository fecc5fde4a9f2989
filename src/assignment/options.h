#pragma once
// An algorithm's options: one struct per algorithm, declared with DGP_OPTIONS from a list
// of fields, so that the struct, its schema (what `dgp run --help`, the viewer's panel and
// the grader show) and its parser are generated from one place and cannot drift apart.
//
//   #define DGP_LOOP_WEIGHTS(X) X(warren) X(loop)
//   DGP_ENUM(LoopWeights, DGP_LOOP_WEIGHTS)
//   #define DGP_LOOP_OPTIONS(X) X(int, levels, 1, 1, 6, "how many times to subdivide") ...
//   DGP_OPTIONS(LoopOptions, DGP_LOOP_OPTIONS)
//
// X(type, name, default, min, max, help): type is int, double, bool or an enum declared
// with DGP_ENUM; min and max bound an int or double field and are ignored otherwise.

#include <charconv>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "mesh/errors.h"

#define DGP_ENUM_VALUE_(name) name,
#define DGP_ENUM_NAME_(name) #name,
// An enum class whose value names are known at run time (enum_names(Name{})).
#define DGP_ENUM(Name, LIST)                                                  \
  enum class Name { LIST(DGP_ENUM_VALUE_) };                                  \
  inline constexpr std::string_view Name##_names_[] = {LIST(DGP_ENUM_NAME_)}; \
  constexpr std::span<const std::string_view> enum_names(Name) { return Name##_names_; }

#define DGP_OPTION_FIELD_(type, name, fallback, low, high, help) type name = fallback;
#define DGP_OPTION_VISIT_(type, name, fallback, low, high, help) \
  visit(::dgp::option_spec<type>(#name, low, high, help), self.name);
// A plain struct of the listed fields with their defaults, and for_each_option(), which
// hands each field's OptionSpec and a reference to it to a visitor, in list order.
#define DGP_OPTIONS(Name, LIST)                              \
  struct Name {                                              \
    LIST(DGP_OPTION_FIELD_)                                  \
    template <class Self, class Visit>                       \
    static void for_each_option(Self& self, Visit&& visit) { \
      LIST(DGP_OPTION_VISIT_)                                \
    }                                                        \
    bool operator==(const Name&) const = default;            \
  };

namespace dgp {

enum class OptionType { Int, Double, Bool, Enum };

// What the schema says of one option. min/max hold for Int and Double; choices for Enum.
struct OptionSpec {
  std::string_view name;
  OptionType type;
  double min = 0;
  double max = 0;
  std::string_view help;
  std::span<const std::string_view> choices;
};

// One option of a schema, with its default value as text ("1", "0.5", "true", "warren").
struct OptionInfo {
  OptionSpec spec;
  std::string default_value;
};

template <class T>
constexpr OptionSpec option_spec(std::string_view name, double min, double max,
                                 std::string_view help) {
  if constexpr (std::is_same_v<T, bool>)
    return {name, OptionType::Bool, 0, 1, help, {}};
  else if constexpr (std::is_same_v<T, int>)
    return {name, OptionType::Int, min, max, help, {}};
  else if constexpr (std::is_same_v<T, double>)
    return {name, OptionType::Double, min, max, help, {}};
  else {
    static_assert(std::is_enum_v<T>, "an option is int, double, bool or a DGP_ENUM");
    return {name, OptionType::Enum, 0, 0, help, enum_names(T{})};
  }
}

namespace options_detail {
// Each parser throws InvalidInput naming the option, the text and what is allowed.
int parse_int(const OptionSpec& spec, std::string_view text);
double parse_double(const OptionSpec& spec, std::string_view text);
bool parse_bool(const OptionSpec& spec, std::string_view text);
std::size_t parse_choice(const OptionSpec& spec, std::string_view text);
std::string format_double(double value);  // shortest text that reads back exactly

template <class T>
void parse_into(const OptionSpec& spec, std::string_view text, T& field) {
  if constexpr (std::is_same_v<T, bool>)
    field = parse_bool(spec, text);
  else if constexpr (std::is_same_v<T, int>)
    field = parse_int(spec, text);
  else if constexpr (std::is_same_v<T, double>)
    field = parse_double(spec, text);
  else
    field = static_cast<T>(parse_choice(spec, text));
}

template <class T>
std::string format(const OptionSpec& spec, const T& field) {
  if constexpr (std::is_same_v<T, bool>)
    return field ? "true" : "false";
  else if constexpr (std::is_same_v<T, int>)
    return std::to_string(field);
  else if constexpr (std::is_same_v<T, double>)
    return format_double(field);
  else
    return std::string(spec.choices[static_cast<std::size_t>(field)]);
}
}  // namespace options_detail

// Every option of T, in declaration order, with its default.
template <class T>
std::vector<OptionInfo> options_schema() {
  std::vector<OptionInfo> schema;
  const T defaults{};
  T::for_each_option(defaults, [&](const OptionSpec& spec, const auto& field) {
    schema.push_back({spec, options_detail::format(spec, field)});
  });
  return schema;
}

// Sets option `key` from its text. \throw InvalidInput for an unknown key (naming the
// known ones), a value of the wrong type, out of range or not one of the choices.
template <class T>
void set_option(T& options, std::string_view key, std::string_view value) {
  bool found = false;
  T::for_each_option(options, [&](const OptionSpec& spec, auto& field) {
    if (spec.name != key) return;
    options_detail::parse_into(spec, value, field);
    found = true;
  });
  if (found) return;
  std::string known;
  T::for_each_option(options, [&](const OptionSpec& spec, const auto&) {
    known += known.empty() ? "" : ", ";
    known += spec.name;
  });
  throw InvalidInput("unknown option '" + std::string(key) + "' (options: " + known + ")");
}

// The text of option `key`'s current value. \throw InvalidInput for an unknown key.
template <class T>
std::string option_value(const T& options, std::string_view key) {
  std::string text;
  bool found = false;
  T::for_each_option(options, [&](const OptionSpec& spec, const auto& field) {
    if (spec.name != key) return;
    text = options_detail::format(spec, field);
    found = true;
  });
  if (!found) throw InvalidInput("unknown option '" + std::string(key) + "'");
  return text;
}

// The value `text` of an option with this spec, checked and in its canonical text ("on"
// becomes "true", "3.50" "3.5"), for code that holds a schema rather than the struct.
// \throw InvalidInput as set_option().
std::string canonical_value(const OptionSpec& spec, std::string_view text);

// Splits "key=value". \throw InvalidInput when there is no '=' or no key.
std::pair<std::string_view, std::string_view> split_assignment(std::string_view assignment);

// T's defaults with each "key=value" applied in order. \throw as set_option().
template <class T>
T make_options(std::span<const std::string> assignments) {
  T options{};
  for (const std::string& assignment : assignments) {
    const auto [key, value] = split_assignment(assignment);
    set_option(options, key, value);
  }
  return options;
}

}  // namespace dgp
