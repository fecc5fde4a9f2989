#pragma once
// Meshes compared as sets of faces: each face the cyclic sequence of its vertex labels,
// rotated to start at its smallest label, and the whole set sorted. Internal to
// dgp_crosscheck (it does not depend on mesh isomorphism, which anchors differently).

#include <algorithm>
#include <string>
#include <vector>

#include "crosscheck/bridge.h"

namespace dgp::crosscheck {

using FaceKey = std::vector<Index>;

// Rotates a face's cycle to start at its smallest label [O(degree)].
FaceKey normalised(FaceKey cycle);

// Our faces, labelled by vertex index (packed = false) or by rank among live vertices
// (packed = true, the numbering to_soup and to_openmesh give) [O(H + F log F)].
std::vector<FaceKey> face_set(const Mesh& mesh, bool packed);

// OpenMesh's non-deleted faces, labelled through index_of (OpenMesh idx -> label) [O(H + F log F)].
template <class OMesh>
std::vector<FaceKey> face_set(const OMesh& mesh, const std::vector<Index>& index_of) {
  std::vector<FaceKey> faces;
  for (auto f : mesh.faces()) {
    FaceKey key;
    for (auto v : mesh.fv_range(f))
      key.push_back(static_cast<std::size_t>(v.idx()) < index_of.size() ? index_of[v.idx()]
                                                                        : kNoIndex);
    faces.push_back(normalised(std::move(key)));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// "" when the sorted sets are equal, else one sentence naming a face only one side has.
std::string face_set_difference(const std::vector<FaceKey>& ours,
                                const std::vector<FaceKey>& theirs);

// "(3 7 12)".
std::string describe(const FaceKey& face);

}  // namespace dgp::crosscheck
