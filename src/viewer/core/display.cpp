#include "viewer/core/display.h"

#include <algorithm>
#include <cmath>

#include "mesh/errors.h"

namespace dgp::viewer {

const char* color_map_name(ColorMap map) {
  static const char* const names[] = {"none", "valence", "angle", "scalar"};
  return names[int(map)];
}

const char* shading_name(Shading shading) { return shading == Shading::Flat ? "flat" : "smooth"; }

ColorMap parse_color_map(std::string_view name) {
  for (ColorMap map : {ColorMap::None, ColorMap::Valence, ColorMap::Angle, ColorMap::Scalar}) {
    if (name == color_map_name(map)) return map;
  }
  throw InvalidInput("color_map: unknown map '" + std::string(name) +
                     "' (none, valence, angle or scalar)");
}

Shading parse_shading(std::string_view name) {
  if (name == "flat") return Shading::Flat;
  if (name == "smooth") return Shading::Smooth;
  throw InvalidInput("shading: unknown shading '" + std::string(name) + "' (flat or smooth)");
}

namespace {
bool parse_bool(std::string_view name, std::string_view value) {
  if (value == "on" || value == "true" || value == "1" || value == "yes") return true;
  if (value == "off" || value == "false" || value == "0" || value == "no") return false;
  throw InvalidInput(std::string(name) + ": expected on or off (got '" + std::string(value) + "')");
}
}  // namespace

void set_option(DisplayOptions& options, std::string_view name, std::string_view value) {
  if (name == "shading")
    options.shading = parse_shading(value);
  else if (name == "color_map")
    options.color_map = parse_color_map(value);
  else if (name == "wireframe")
    options.wireframe = parse_bool(name, value);
  else if (name == "vertices")
    options.vertices = parse_bool(name, value);
  else if (name == "arrows")
    options.arrows = parse_bool(name, value);
  else if (name == "boundary")
    options.boundary = parse_bool(name, value);
  else if (name == "presentation")
    options.presentation = parse_bool(name, value);
  else if (name == "intersections")
    options.intersections = parse_bool(name, value);
  else {
    throw InvalidInput("unknown display option '" + std::string(name) +
                       "' (shading, color_map, wireframe, vertices, arrows, boundary, "
                       "presentation, intersections)");
  }
}

namespace {
Rgba mix(const Rgba& a, const Rgba& b, double t) {
  Rgba c{};
  for (int i = 0; i < 4; ++i) c[i] = std::uint8_t(std::lround(a[i] + (b[i] - a[i]) * t));
  return c;
}
}  // namespace

Rgba sequential(double t) {
  static const Rgba stops[] = {{68, 1, 84, 255},
                               {59, 82, 139, 255},
                               {33, 145, 140, 255},
                               {94, 201, 98, 255},
                               {253, 231, 37, 255}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(int(t), 3);
  return mix(stops[i], stops[i + 1], t - i);
}

Rgba diverging(double t) {
  constexpr Rgba blue{40, 80, 220, 255}, white{245, 245, 245, 255}, red{215, 40, 40, 255};
  t = std::clamp(std::isfinite(t) ? t : 0.0, -1.0, 1.0);
  return t < 0 ? mix(white, blue, -t) : mix(white, red, t);
}

Rgba valence_color(int valence, bool boundary) {
  return diverging((valence - (boundary ? 4 : 6)) / 3.0);
}

Rgba angle_color(double min_angle_degrees) { return sequential(min_angle_degrees / 60.0); }

}  // namespace dgp::viewer
