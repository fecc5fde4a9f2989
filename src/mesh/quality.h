#pragma once
// Mesh quality statistics: what `dgp info` prints and the grader compares.

#include <cstddef>
#include <map>
#include <string>

#include "mesh/mesh.h"

namespace dgp {

struct Topology {
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0, components = 0;
  long euler_characteristic = 0;  // V - E + F
  // Genus from chi = 2c - 2g - b over all components; -1 if it is not a whole number.
  long genus = 0;
  bool triangle_mesh = false;
};

struct QualityStats {
  std::map<int, std::size_t> valence_histogram;  // valence -> count of vertices
  double valence_deviation = 0;  // mean |valence - target|, target 6 inside and 4 on the boundary
  double min_angle_degrees = 0, max_angle_degrees = 0, mean_angle_degrees = 0;
  double mean_edge_length = 0, edge_length_stddev = 0;
  double delaunay_fraction = 0;  // interior edges of triangle pairs with alpha + beta <= pi
  // The edges that fraction is over: interior edges whose two faces are triangles. Edges next
  // to a polygon are left out; with none at all (a quad mesh) the fraction is 1 (vacuous).
  std::size_t delaunay_edges = 0;
  double surface_area = 0;
};

// Counts, boundary loops and components (an isolated vertex counts as one; genus ignores
// them, since a point is not a surface) [O(V + E + F)].
Topology topology(const Mesh& mesh);
// Valence, angle (every face corner, in [0, 180]), edge length, Delaunay and area statistics;
// a mesh without faces or edges gets zeros for those (Delaunay fraction: 1) [O(V + E + F)].
QualityStats quality(const Mesh& mesh);
// A fixed-width text table of both, as `dgp info` prints it.
std::string format_quality_table(const Topology& topology, const QualityStats& stats);

}  // namespace dgp
