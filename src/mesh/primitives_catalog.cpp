// The primitive catalog: names, descriptions and typed parameters for the command line and
// scene files. Parameters arrive as doubles, so every value is checked (finite, whole where
// an integer is needed, within range) before it is converted, and the shape functions
// then check their own combined limits (face budget, torus radii).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mesh/errors.h"
#include "mesh/primitives.h"

namespace dgp {
namespace {

enum class ParamKind { Integer, Flag, Positive };

struct ParamSpec {
  const char* name;
  double default_value;
  ParamKind kind;
  double min = 0, max = 0;  // inclusive; a Positive value must be in (0, max]
};

using Values = std::map<std::string, double>;

struct Entry {
  const char* name;
  const char* description;
  std::vector<ParamSpec> params;
  std::function<Mesh(const Values&)> build;
};

constexpr double kMaxCount = 1 << 20;  // a per-parameter cap; the face budget is stricter
constexpr double kMaxLength = 1e6;     // far beyond any scene, far below overflow

int whole(const Values& values, const char* name) { return int(values.at(name)); }

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {"tetrahedron",
       "regular tetrahedron on the unit sphere (4 triangles)",
       {},
       [](const Values&) { return tetrahedron(); }},
      {"cube",
       "unit cube centred at the origin (6 quads)",
       {},
       [](const Values&) { return cube(); }},
      {"icosphere",
       "subdivided icosahedron on the unit sphere (20 * 4^levels triangles)",
       {{"levels", 2, ParamKind::Integer, 0, 8}},
       [](const Values& v) { return icosphere(whole(v, "levels")); }},
      {"uv_sphere",
       "unit latitude-longitude sphere: triangle fans at the poles, quad bands",
       {{"slices", 16, ParamKind::Integer, 3, kMaxCount},
        {"stacks", 8, ParamKind::Integer, 2, kMaxCount}},
       [](const Values& v) { return uv_sphere(whole(v, "slices"), whole(v, "stacks")); }},
      {"torus",
       "torus of quads around the z axis, radii R > r (genus 1)",
       {{"major", 24, ParamKind::Integer, 3, kMaxCount},
        {"minor", 12, ParamKind::Integer, 3, kMaxCount},
        {"R", 1.0, ParamKind::Positive, 0, kMaxLength},
        {"r", 0.35, ParamKind::Positive, 0, kMaxLength}},
       [](const Values& v) {
         return torus(whole(v, "major"), whole(v, "minor"), v.at("R"), v.at("r"));
       }},
      {"grid",
       "unit square in the xy plane, nx * ny cells (triangles, or quads with quads=1)",
       {{"nx", 10, ParamKind::Integer, 1, kMaxCount},
        {"ny", 10, ParamKind::Integer, 1, kMaxCount},
        {"quads", 0, ParamKind::Flag}},
       [](const Values& v) { return grid(whole(v, "nx"), whole(v, "ny"), v.at("quads") == 0); }},
      {"disk",
       "unit disk of triangles, ring k has k * sectors vertices (one boundary loop)",
       {{"rings", 4, ParamKind::Integer, 1, kMaxCount},
        {"sectors", 6, ParamKind::Integer, 3, kMaxCount}},
       [](const Values& v) { return disk(whole(v, "rings"), whole(v, "sectors")); }},
      {"cylinder",
       "open unit-radius cylinder of height 1 (quads, or triangles=1)",
       {{"slices", 16, ParamKind::Integer, 3, kMaxCount},
        {"stacks", 4, ParamKind::Integer, 1, kMaxCount},
        {"triangles", 0, ParamKind::Flag}},
       [](const Values& v) {
         return cylinder(whole(v, "slices"), whole(v, "stacks"), v.at("triangles") != 0);
       }},
      {"schwarz_lantern",
       "Schwarz lantern on the unit cylinder: area diverges when stacks outgrow slices^2",
       {{"slices", 8, ParamKind::Integer, 3, kMaxCount},
        {"stacks", 4, ParamKind::Integer, 1, kMaxCount}},
       [](const Values& v) { return schwarz_lantern(whole(v, "slices"), whole(v, "stacks")); }},
  };
  return table;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

template <class Range, class Name>
std::string join_names(const Range& range, Name name) {
  std::string list;
  for (const auto& item : range) list += (list.empty() ? "" : ", ") + std::string(name(item));
  return list;
}

// Throws unless `value` is acceptable for `spec`; the message names the primitive.
void check_value(const Entry& entry, const ParamSpec& spec, double value) {
  const std::string where =
      std::string("make_primitive: ") + entry.name + " parameter '" + spec.name + "' ";
  if (!std::isfinite(value))
    throw InvalidInput(where + "must be finite (got " + number(value) + ")");
  switch (spec.kind) {
    case ParamKind::Positive:
      if (!(value > 0)) throw InvalidInput(where + "must be positive (got " + number(value) + ")");
      if (value > spec.max)
        throw InvalidInput(where + "must be at most " + number(spec.max) + " (got " +
                           number(value) + ")");
      return;
    case ParamKind::Flag:
      if (value != 0 && value != 1)
        throw InvalidInput(where + "must be 0 or 1 (got " + number(value) + ")");
      return;
    case ParamKind::Integer:
      if (value != std::floor(value))
        throw InvalidInput(where + "must be a whole number (got " + number(value) + ")");
      if (value < spec.min || value > spec.max)
        throw InvalidInput(where + "must be between " + number(spec.min) + " and " +
                           number(spec.max) + " (got " + number(value) + ")");
      return;
  }
}

}  // namespace

const std::vector<PrimitiveInfo>& primitive_catalog() {
  static const std::vector<PrimitiveInfo> catalog = [] {
    std::vector<PrimitiveInfo> infos;
    for (const Entry& entry : entries()) {
      PrimitiveInfo info{entry.name, entry.description, {}};
      for (const ParamSpec& spec : entry.params) info.defaults[spec.name] = spec.default_value;
      infos.push_back(std::move(info));
    }
    return infos;
  }();
  return catalog;
}

Mesh make_primitive(const std::string& name, const std::map<std::string, double>& params) {
  const auto& table = entries();
  const auto entry =
      std::find_if(table.begin(), table.end(), [&](const Entry& e) { return name == e.name; });
  if (entry == table.end())
    throw InvalidInput("make_primitive: unknown primitive '" + name + "' (known: " +
                       join_names(table, [](const Entry& e) { return e.name; }) + ")");
  Values values;
  for (const ParamSpec& spec : entry->params) values[spec.name] = spec.default_value;
  for (const auto& [key, value] : params) {
    const auto spec = std::find_if(entry->params.begin(), entry->params.end(),
                                   [&](const ParamSpec& s) { return key == s.name; });
    if (spec == entry->params.end())
      throw InvalidInput("make_primitive: unknown parameter '" + key + "' for " + entry->name +
                         (entry->params.empty()
                              ? std::string(" (it takes no parameters)")
                              : " (known: " + join_names(entry->params, [](const ParamSpec& s) {
                                  return s.name;
                                }) + ")"));
    check_value(*entry, *spec, value);
    values[key] = value;
  }
  return entry->build(values);
}

}  // namespace dgp
