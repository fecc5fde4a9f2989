#pragma once
// Generated meshes for tests, demos and the notes' lessons. All counter-clockwise seen
// from outside, deterministic, and valid by construction. Each throws InvalidInput for a
// count below its minimum or a request of more than 2^21 faces [O(faces)].

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace dgp {

Mesh tetrahedron();                      // V4 E6 F4, genus 0
Mesh cube();                             // 6 quads, V8 E12
Mesh icosphere(int levels);              // 20 * 4^levels triangles, unit sphere
Mesh uv_sphere(int slices, int stacks);  // triangle caps, quad bands
Mesh torus(int major_segments, int minor_segments, double major_radius = 1.0,
           double minor_radius = 0.35);  // quads, genus 1
// Unit square [0, 1]^2 at z = 0; triangles split each cell along (i, j) -> (i + 1, j + 1).
Mesh grid(int nx, int ny, bool triangles = true);  // unit square, one boundary loop
// Unit disk at z = 0 whose ring k (radius k / rings) has k * sectors vertices.
Mesh disk(int rings, int sectors);  // triangles, one boundary loop
// Radius 1 around the z axis, z in [-0.5, 0.5]; the lantern has the same dimensions.
Mesh cylinder(int slices, int stacks, bool triangles = false);  // open: two boundary loops
// The Schwarz lantern: `stacks` bands of triangles between stacks + 1 rings of `slices`
// vertices, each ring rotated half a step; its area does not converge to the cylinder's
// when stacks grow faster than slices squared.
Mesh schwarz_lantern(int slices, int stacks);

// Moves every vertex by a seeded uniform offset of at most `fraction` of its shortest
// incident edge, so the mesh stays embedded for fraction < 0.5. The offsets (uniform in a
// ball) come from std::mt19937_64's raw draws, so every standard library gives the same mesh.
// Connectivity is unchanged. \throw InvalidInput unless 0 <= fraction <= 1 [O(V + E)].
void jitter(Mesh& mesh, double fraction, std::uint64_t seed);

// Name-driven construction for the command line and scene files.
struct PrimitiveInfo {
  std::string name;                        // "icosphere"
  std::string description;                 // one line for --help
  std::map<std::string, double> defaults;  // parameter -> default, e.g. {"levels", 2}
};
const std::vector<PrimitiveInfo>& primitive_catalog();
// \throw InvalidInput naming an unknown primitive or parameter, or a value out of range.
Mesh make_primitive(const std::string& name, const std::map<std::string, double>& params = {});

}  // namespace dgp
