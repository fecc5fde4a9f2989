#pragma once
// Builds a halfedge mesh from a polygon soup (faces of any degree >= 3). It either returns
// a valid mesh or throws BuildError listing every problem with its face index; it never
// builds half a mesh and never crashes on bad input.

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/errors.h"
#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace dgp {

// What happens to soup vertices that no face uses. There is no silent default: Keep is
// the default and a dropped count is always reported in BuildResult.
enum class IsolatedVertices { Keep, Drop };

struct BuildOptions {
  IsolatedVertices isolated = IsolatedVertices::Keep;
  std::size_t max_problems = 100;  // problems listed beyond this are counted, not kept
};

enum class BuildProblemKind {
  IndexOutOfRange,          // a corner names a vertex that does not exist
  RepeatedVertex,           // a face names the same vertex twice
  TooFewVertices,           // a face with fewer than 3 corners
  NonManifoldEdge,          // an edge shared by 3 or more faces
  InconsistentOrientation,  // two faces traverse their shared edge in the same direction
  ComplexVertex,            // the faces around a vertex form more than one fan
  NonFiniteCoordinate,      // a position with NaN or infinity
};
const char* problem_name(BuildProblemKind kind);  // "non-manifold edge", ...

struct BuildProblem {
  BuildProblemKind kind;
  Index face = kNoIndex;    // the soup face, or kNoIndex for a vertex problem
  Index vertex = kNoIndex;  // the soup vertex involved, where there is one
  std::string message;      // one line: "face 12: edge (3, 4) is shared by 3 faces (7, 9, 12)"
};

class BuildError : public TopologyError {
 public:
  BuildError(std::vector<BuildProblem> problems, std::size_t total);
  const std::vector<BuildProblem>& problems() const { return problems_; }
  std::size_t total() const { return total_; }  // including those beyond max_problems

 private:
  std::vector<BuildProblem> problems_;
  std::size_t total_;
};

struct BuildResult {
  Mesh mesh;
  std::vector<Index> vertex_map;  // soup vertex -> mesh vertex (kNoIndex if dropped)
  std::size_t dropped_isolated = 0;
};

// Every problem of the soup, without building anything [O(corners log corners)].
// \throw InvalidInput if face_begin does not partition corners or the soup is too large
// for 32-bit indices (a broken container, not a surface problem).
std::vector<BuildProblem> check_soup(const PolygonSoup& soup, const BuildOptions& options = {});

// \throw BuildError listing every problem (up to options.max_problems); InvalidInput as
// check_soup.
BuildResult build_mesh(const PolygonSoup& soup, const BuildOptions& options = {});
// The same, consuming the soup: its positions move into the mesh and its arrays are freed
// as the mesh is filled, for a lower peak. Left empty when it builds, unchanged when it throws.
BuildResult build_mesh(PolygonSoup&& soup, const BuildOptions& options = {});

// Shorthand for build_mesh(soup).mesh.
Mesh mesh_from_soup(const PolygonSoup& soup, const BuildOptions& options = {});

}  // namespace dgp
