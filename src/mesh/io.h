#pragma once
// Mesh files: OBJ (polygons; texture and normal indices ignored; negative indices), OFF,
// and PLY (ASCII and binary little-endian). Every failure throws IOError naming the file
// and the line or element; a bad file never crashes, hangs, or allocates out of proportion
// to its size.

#include <optional>
#include <string>

#include "mesh/builder.h"
#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace dgp {

enum class MeshFormat { Obj, Off, PlyAscii, PlyBinary };

// From the extension: .obj, .off, .ply (binary when writing). \throw IOError otherwise.
MeshFormat format_from_path(const std::string& path);

// \throw IOError naming the file and line/element.
PolygonSoup read_soup(const std::string& path);
// Positions are written exactly (shortest round-trip decimals, or binary doubles) [O(size)].
// \throw IOError if the file cannot be written; InvalidInput for a soup whose file would not
// read back (an index out of range, a face of fewer than 3 corners, a non-finite position).
void write_soup(const PolygonSoup& soup, const std::string& path,
                std::optional<MeshFormat> format = std::nullopt);

// read_soup + build_mesh. A BuildError becomes an IOError naming the file, the first
// problem's face and the number of problems.
BuildResult read_mesh(const std::string& path, const BuildOptions& options = {});
void write_mesh(const Mesh& mesh, const std::string& path,
                std::optional<MeshFormat> format = std::nullopt);

}  // namespace dgp
