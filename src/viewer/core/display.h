#pragma once
// Display options (what scenes and scripts set, the panels edit) and the colour maps.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dgp::viewer {

using Rgba = std::array<std::uint8_t, 4>;

enum class ColorMap { None, Valence, Angle, Scalar };
enum class Shading { Flat, Smooth };

struct DisplayOptions {
  Shading shading = Shading::Smooth;
  ColorMap color_map = ColorMap::None;
  bool wireframe = true;
  bool vertices = false;
  bool arrows = false;         // halfedge arrows inside their faces
  bool boundary = true;        // boundary loops highlighted
  bool presentation = false;   // large fonts, high contrast, key legend
  bool intersections = false;  // faces crossing another face in the warning colour
};

const char* color_map_name(ColorMap map);   // "none", "valence", "angle", "scalar"
const char* shading_name(Shading shading);  // "flat", "smooth"
// \throw InvalidInput naming the accepted values.
ColorMap parse_color_map(std::string_view name);
Shading parse_shading(std::string_view name);
// Sets one option by its scene/script name ("wireframe", "shading", "color_map", ...) from
// text ("on", "off", "true", "flat", "valence"). \throw InvalidInput for an unknown name or
// value.
void set_option(DisplayOptions& options, std::string_view name, std::string_view value);

// The colours the viewer draws with, fixed so that pixel tests can look for them.
namespace colors {
inline constexpr Rgba kSurface{190, 196, 210, 255};
inline constexpr Rgba kWire{40, 40, 48, 255};
inline constexpr Rgba kArrow{20, 90, 40, 255};
inline constexpr Rgba kBoundary{30, 110, 255, 255};
inline constexpr Rgba kVertex{25, 25, 30, 255};
inline constexpr Rgba kSelection{255, 150, 0, 255};     // orange
inline constexpr Rgba kFocus{255, 0, 255, 255};         // magenta: the current step's elements
inline constexpr Rgba kCulprit{255, 0, 0, 255};         // red: what broke an invariant
inline constexpr Rgba kIntersecting{255, 215, 0, 255};  // yellow: faces crossing another
inline constexpr Rgba kBackground{255, 255, 255, 255};
inline constexpr Rgba kPresentationBackground{0, 0, 0, 255};
}  // namespace colors

// Perceptually ordered map of t in [0, 1] (viridis-like), clamped.
Rgba sequential(double t);
// Blue for t < 0, white at 0, red for t > 0; |t| clamped to 1.
Rgba diverging(double t);
// The valence map: deviation of `valence` from 6 (inside) or 4 (boundary), 3 = saturated.
Rgba valence_color(int valence, bool boundary);
// The angle map: a face's smallest corner angle, 60 degrees best, 0 worst.
Rgba angle_color(double min_angle_degrees);

}  // namespace dgp::viewer
