#pragma once
// The statistics panel: counts, genus and histograms of valence, corner angle and edge
// length. Histograms come from bounded raw walks, so a broken mesh still gets them; the
// genus only when the mesh validates.

#include <cstddef>
#include <optional>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/quality.h"

namespace dgp::viewer {

struct Histogram {
  double min = 0, max = 1;  // the range the bins cover
  std::vector<float> counts;
};

struct MeshStats {
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::optional<Topology> topology;  // absent when the mesh does not validate
  Histogram valence;                 // bins for valence 0..12 (the last counts 12 and above)
  Histogram angle;                   // 18 bins of 10 degrees over [0, 180]
  Histogram edge_length;             // 20 bins over [0, longest edge]
};

// [O(V + E + F) plus validate()]
MeshStats mesh_stats(const Mesh& mesh);

}  // namespace dgp::viewer
