#pragma once
// Scene files (scenes/*.json): what to open, how to look at it and what to run, so that
// `dgp-view scenes/NAME.json` opens ready to step in class. Example:
//   {"mesh": "blobby.off",
//    "camera": {"yaw": 30, "pitch": 20, "zoom": 1.0},
//    "display": {"shading": "flat", "wireframe": true, "color_map": "valence"},
//    "algorithm": {"name": "random_local_operations", "parameters": {"count": 300},
//                  "track": "reference", "checked": true, "run": true},
//    (an algorithm may also give "ops_track": whose local operations it calls)
//    "presentation": false}
// "mesh" is relative to the scene file; "primitive": "icosphere 2" may replace it.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"
#include "viewer/core/camera.h"
#include "viewer/core/display.h"

namespace dgp::viewer {

struct SceneCamera {
  double yaw_degrees = 0, pitch_degrees = 0;
  double zoom = 1.0;  // > 1 moves closer than the fitted distance
};

struct SceneAlgorithm {
  std::string name;
  std::vector<std::pair<std::string, std::string>> parameters;  // as text, set_parameter() parses
  std::string track;                                            // "" = the build's default track
  std::string ops_track;  // whose local operations the algorithm calls; "" = track's
  bool checked = false;
  bool run = false;  // start it when the scene opens
};

// A failed graded test (`dgp replay TEST-ID --view`): its task file, whose operations are
// run on the scene's mesh, the operation to stop before, and whose functions run.
//   "replay": {"task": "task.json", "stop_before": 225, "track": "student"}
struct SceneReplay {
  std::string task_path;        // resolved against the scene file's directory
  std::size_t stop_before = 0;  // from 1; 0 stops at the end
  std::string track = "student";
};

struct Scene {
  std::string mesh_path;  // resolved against the scene file's directory
  std::string primitive;  // "icosphere 2", "grid 8 8", "torus 24 12", "disk 6 8"
  SceneCamera camera;
  DisplayOptions display;
  std::optional<SceneAlgorithm> algorithm;
  std::optional<SceneReplay> replay;
  int width = 1280, height = 800;
};

// Parses a scene file. \throw IOError when it cannot be read, InvalidInput naming the file
// and the key for a malformed one [O(size)].
Scene read_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path);
// A primitive from "NAME ARGS...". \throw InvalidInput for an unknown name or bad arguments.
Mesh primitive_from_spec(const std::string& spec);
// Loads the scene's mesh (file or primitive). \throw as read_mesh / make_primitive.
Mesh load_scene_mesh(const Scene& scene);
// Points the camera as the scene says, after fitting it to the mesh [O(V)].
void apply_camera(const SceneCamera& scene, const Mesh& mesh, Camera& camera);

}  // namespace dgp::viewer
