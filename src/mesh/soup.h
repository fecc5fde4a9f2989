#pragma once
// A polygon soup: positions plus faces as lists of position indices, stored flat.
// It is what files hold and what the builder turns into a Mesh.
//
// Example: PolygonSoup soup; soup.positions = {...}; soup.add_face({0, 1, 2});

#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/handles.h"

namespace dgp {

struct PolygonSoup {
  std::vector<glm::dvec3> positions;
  std::vector<Index> corners;              // every face's corners, concatenated
  std::vector<std::size_t> face_begin{0};  // face f is corners[face_begin[f], face_begin[f+1])

  std::size_t n_faces() const { return face_begin.size() - 1; }
  std::span<const Index> face(std::size_t f) const {
    return {corners.data() + face_begin[f], face_begin[f + 1] - face_begin[f]};
  }
  void add_face(std::span<const Index> face) {
    corners.insert(corners.end(), face.begin(), face.end());
    face_begin.push_back(corners.size());
  }
  void add_face(std::initializer_list<Index> face) {
    add_face(std::span(face.begin(), face.size()));
  }
  bool operator==(const PolygonSoup&) const = default;
};

class Mesh;

// The mesh's live vertices and faces in index order, each face starting at its halfedge
// (so the cyclic order is kept) [O(V + H)]. Erased elements are skipped and indices packed.
PolygonSoup to_soup(const Mesh& mesh);

}  // namespace dgp
