#include "crosscheck/face_sets.h"

#include <algorithm>
#include <iterator>

namespace dgp::crosscheck {

FaceKey normalised(FaceKey cycle) {
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  return cycle;
}

std::vector<FaceKey> face_set(const Mesh& mesh, bool packed) {
  std::vector<Index> label(mesh.vertex_slots(), kNoIndex);
  Index rank = 0;
  for (Vertex v : mesh.vertices()) label[v.index()] = packed ? rank++ : v.index();
  std::vector<FaceKey> faces;
  faces.reserve(mesh.n_faces());
  for (Face f : mesh.faces()) {
    FaceKey key;
    for (Vertex v : f.vertices()) key.push_back(label[v.index()]);
    faces.push_back(normalised(std::move(key)));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::string describe(const FaceKey& face) {
  std::string text = "(";
  for (std::size_t i = 0; i < face.size(); ++i) {
    if (i > 0) text += ' ';
    text += face[i] == kNoIndex ? std::string("?") : std::to_string(face[i]);
  }
  return text + ")";
}

std::string face_set_difference(const std::vector<FaceKey>& ours,
                                const std::vector<FaceKey>& theirs) {
  if (ours == theirs) return "";
  std::vector<FaceKey> only;
  std::set_difference(ours.begin(), ours.end(), theirs.begin(), theirs.end(),
                      std::back_inserter(only));
  const std::string counts =
      " (" + std::to_string(ours.size()) + " faces vs " + std::to_string(theirs.size()) + ")";
  if (!only.empty()) return "face " + describe(only.front()) + " is only in ours" + counts;
  std::set_difference(theirs.begin(), theirs.end(), ours.begin(), ours.end(),
                      std::back_inserter(only));
  if (!only.empty()) return "face " + describe(only.front()) + " is only in OpenMesh" + counts;
  return "the same faces appear a different number of times" + counts;
}

}  // namespace dgp::crosscheck
