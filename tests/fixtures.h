#pragma once
// Shared test fixtures: small named meshes in groups, so a test can run one check over every
// mesh of a kind. All are valid and small (at most a few hundred faces) to keep tests fast.
//
// Example:
//   for (NamedMesh& m : closed_triangle_meshes()) {
//     INFO(m.name);
//     CHECK(validate(m.mesh).ok());
//   }

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/builder.h"
#include "mesh/io.h"
#include "mesh/mesh.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"

namespace dgp::test {

struct NamedMesh {
  std::string name;  // says how it was made, e.g. "icosphere(1) jittered 0.2 seed 7"
  Mesh mesh;
};

// Fans every face of a (packed) mesh from its first corner into triangles: fine for the
// convex faces of the primitives.
inline Mesh fan_triangulated(const Mesh& mesh) {
  PolygonSoup soup;
  soup.positions = mesh.positions();
  for (Face f : mesh.faces()) {
    std::vector<Index> corners;
    for (Vertex v : f.vertices()) corners.push_back(v.index());
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
      soup.add_face({corners[0], corners[i], corners[i + 1]});
  }
  return mesh_from_soup(soup);
}

// A mesh from explicit positions and faces (lists of position indices).
inline Mesh from_faces(std::vector<glm::dvec3> positions, std::vector<std::vector<Index>> faces) {
  PolygonSoup soup;
  soup.positions = std::move(positions);
  for (const auto& f : faces) soup.add_face(f);
  return mesh_from_soup(soup);
}

inline Mesh jittered(Mesh mesh, double fraction, std::uint64_t seed) {
  jitter(mesh, fraction, seed);
  return mesh;
}

// One triangle in the xy plane, counter-clockwise from +z: three boundary vertices.
inline Mesh single_triangle() { return from_faces({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}); }

// Closed, triangles only: genus 0 and genus 1.
inline std::vector<NamedMesh> closed_triangle_meshes() {
  std::vector<NamedMesh> meshes;
  meshes.push_back({"tetrahedron", tetrahedron()});
  meshes.push_back({"icosphere(0)", icosphere(0)});
  meshes.push_back({"icosphere(1)", icosphere(1)});
  meshes.push_back({"icosphere(1) jittered 0.2 seed 7", jittered(icosphere(1), 0.2, 7)});
  meshes.push_back({"uv_sphere(6, 4) triangulated", fan_triangulated(uv_sphere(6, 4))});
  meshes.push_back({"torus(8, 5) triangulated", fan_triangulated(torus(8, 5))});
  return meshes;
}

// Triangles with one or more boundary loops.
inline std::vector<NamedMesh> boundary_triangle_meshes() {
  std::vector<NamedMesh> meshes;
  meshes.push_back({"single triangle", single_triangle()});
  meshes.push_back({"grid(3, 2)", grid(3, 2)});
  meshes.push_back({"disk(2, 6)", disk(2, 6)});
  meshes.push_back({"disk(3, 5) jittered 0.2 seed 3", jittered(disk(3, 5), 0.2, 3)});
  meshes.push_back({"cylinder(6, 2, triangles)", cylinder(6, 2, true)});
  meshes.push_back({"schwarz_lantern(6, 3)", schwarz_lantern(6, 3)});
  return meshes;
}

// Meshes with at least one face of degree 4 or more, closed or not.
inline std::vector<NamedMesh> polygon_meshes() {
  std::vector<NamedMesh> meshes;
  meshes.push_back({"cube", cube()});
  meshes.push_back({"uv_sphere(6, 4)", uv_sphere(6, 4)});
  meshes.push_back({"torus(6, 4)", torus(6, 4)});
  meshes.push_back({"grid(3, 2, quads)", grid(3, 2, false)});
  meshes.push_back({"cylinder(5, 2)", cylinder(5, 2)});
  return meshes;
}

// Every mesh with a boundary, triangles or polygons.
inline std::vector<NamedMesh> boundary_meshes() {
  std::vector<NamedMesh> meshes = boundary_triangle_meshes();
  meshes.push_back({"grid(3, 2, quads)", grid(3, 2, false)});
  meshes.push_back({"cylinder(5, 2)", cylinder(5, 2)});
  return meshes;
}

inline std::vector<NamedMesh> triangle_meshes() {
  std::vector<NamedMesh> meshes = closed_triangle_meshes();
  for (NamedMesh& m : boundary_triangle_meshes()) meshes.push_back(std::move(m));
  return meshes;
}

// The .off meshes in `folder` (the project's scenes/: DGP_SOURCE_DIR "/scenes"), named by
// file name, in name order.
inline std::vector<NamedMesh> scene_meshes(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".off") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  std::vector<NamedMesh> meshes;
  for (const auto& path : paths)
    meshes.push_back({path.filename().string(), read_mesh(path.string()).mesh});
  return meshes;
}

inline bool is_triangle_mesh(const Mesh& mesh) {
  for (Face f : mesh.faces())
    if (!f.is_triangle()) return false;
  return true;
}

inline std::vector<NamedMesh> all_meshes() {
  std::vector<NamedMesh> meshes = triangle_meshes();
  for (NamedMesh& m : polygon_meshes()) meshes.push_back(std::move(m));
  return meshes;
}

}  // namespace dgp::test
