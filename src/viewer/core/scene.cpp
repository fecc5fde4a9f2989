#include "viewer/core/scene.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh/errors.h"
#include "mesh/io.h"
#include "mesh/primitives.h"

namespace dgp::viewer {
namespace {

using nlohmann::json;

std::string value_text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "on" : "off";
  return value.dump();
}

void parse_display(const json& display, DisplayOptions& options) {
  for (const auto& [key, value] : display.items()) set_option(options, key, value_text(value));
}

SceneAlgorithm parse_algorithm(const json& a) {
  SceneAlgorithm out;
  out.name = a.at("name").get<std::string>();
  if (a.contains("parameters")) {
    for (const auto& [key, value] : a.at("parameters").items())
      out.parameters.emplace_back(key, value_text(value));
  }
  out.track = a.value("track", std::string());
  out.ops_track = a.value("ops_track", std::string());
  out.checked = a.value("checked", false);
  out.run = a.value("run", false);
  return out;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path) {
  Scene scene;
  try {
    const json j = json::parse(text);
    if (!j.is_object()) throw InvalidInput("the file must hold a JSON object");
    for (const auto& [key, value] : j.items()) {
      if (key == "mesh") {
        const std::filesystem::path dir = std::filesystem::path(path).parent_path();
        scene.mesh_path = (dir / value.get<std::string>()).string();
      } else if (key == "primitive") {
        scene.primitive = value.get<std::string>();
      } else if (key == "camera") {
        scene.camera.yaw_degrees = value.value("yaw", 0.0);
        scene.camera.pitch_degrees = value.value("pitch", 0.0);
        scene.camera.zoom = value.value("zoom", 1.0);
      } else if (key == "display") {
        parse_display(value, scene.display);
      } else if (key == "algorithm") {
        scene.algorithm = parse_algorithm(value);
      } else if (key == "replay") {
        SceneReplay replay;
        const std::filesystem::path dir = std::filesystem::path(path).parent_path();
        replay.task_path = (dir / value.at("task").get<std::string>()).string();
        replay.stop_before = value.value("stop_before", std::size_t(0));
        replay.track = value.value("track", replay.track);
        scene.replay = replay;
      } else if (key == "presentation") {
        scene.display.presentation = value.get<bool>();
      } else if (key == "window") {
        scene.width = value.at(0).get<int>();
        scene.height = value.at(1).get<int>();
      } else {
        throw InvalidInput(
            "unknown key '" + key +
            "' (mesh, primitive, camera, display, algorithm, replay, presentation, window)");
      }
    }
  } catch (const json::exception& error) {
    throw InvalidInput(path + ": " + error.what());
  } catch (const InvalidInput& error) {
    throw InvalidInput(path + ": " + error.what());
  }
  if (scene.mesh_path.empty() == scene.primitive.empty()) {
    throw InvalidInput(path + ": give exactly one of \"mesh\" and \"primitive\"");
  }
  if (scene.width < 64 || scene.height < 64 || scene.width > 8192 || scene.height > 8192) {
    throw InvalidInput(path + ": window size out of range (64 to 8192 pixels)");
  }
  return scene;
}

Scene read_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IOError(path, "", "cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

Mesh primitive_from_spec(const std::string& spec) {
  std::istringstream in(spec);
  std::string name;
  in >> name;
  std::vector<int> args;
  for (int x; in >> x;) args.push_back(x);
  if (!in.eof()) throw InvalidInput("primitive '" + spec + "': arguments must be whole numbers");
  const auto arg = [&](std::size_t i, int fallback) {
    return i < args.size() ? args[i] : fallback;
  };
  if (name == "tetrahedron") return tetrahedron();
  if (name == "cube") return cube();
  if (name == "icosphere") return icosphere(arg(0, 2));
  if (name == "grid") return grid(arg(0, 8), arg(1, arg(0, 8)));
  if (name == "disk") return disk(arg(0, 5), arg(1, 6));
  if (name == "torus") return torus(arg(0, 24), arg(1, 12));
  if (name == "uv_sphere") return uv_sphere(arg(0, 16), arg(1, 8));
  throw InvalidInput("unknown primitive '" + name +
                     "' (tetrahedron, cube, icosphere N, grid NX NY, disk RINGS SECTORS, torus "
                     "MAJOR MINOR, uv_sphere SLICES STACKS)");
}

Mesh load_scene_mesh(const Scene& scene) {
  if (!scene.primitive.empty()) return primitive_from_spec(scene.primitive);
  return read_mesh(scene.mesh_path).mesh;
}

void apply_camera(const SceneCamera& scene, const Mesh& mesh, Camera& camera) {
  camera.fit(bounding_box(mesh));
  camera.yaw = scene.yaw_degrees * 0.017453292519943295;
  camera.pitch = scene.pitch_degrees * 0.017453292519943295;
  camera.orbit(0, 0);  // clamps the pitch
  if (scene.zoom > 0) camera.distance /= scene.zoom;
}

}  // namespace dgp::viewer
