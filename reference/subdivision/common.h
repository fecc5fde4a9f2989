#pragma once
// Helpers shared by the reference subdivision schemes (handout A2).

#include <string>
#include <type_traits>
#include <vector>

#include <glm/vec3.hpp>

#include "assignment/ops.h"
#include "assignment/options.h"
#include "mesh/mesh.h"

namespace dgp::reference::subdivision {

// Throws InvalidInput naming `function` for an option outside its schema's range (the
// struct may be filled in code, bypassing set_option's checks) [O(options)].
template <class Options>
void require_in_range(const Options& options, const char* function) {
  Options::for_each_option(options, [&](const OptionSpec& spec, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>) {
      if (field < spec.min || field > spec.max)
        throw InvalidInput(std::string(function) + ": " + std::string(spec.name) + " = " +
                           std::to_string(field) + " is outside " + std::to_string(int(spec.min)) +
                           ".." + std::to_string(int(spec.max)));
    }
  });
}

// Throws InvalidInput naming `function` for an empty mesh, an isolated vertex and, when
// triangles_only, a face that is not a triangle or a pillow (two triangles on the same
// three vertices, whose edges cannot be split) [O(V + F)].
void require_subdividable(const Mesh& mesh, const char* function, bool triangles_only);

// The two boundary neighbours of a boundary vertex: 1/8, 3/4, 1/8 [O(1)].
glm::dvec3 boundary_vertex_rule(Vertex v);

// Centroid of a face's corners [O(degree)].
glm::dvec3 centroid(Face f);

// The connectivity shared by linear and Catmull-Clark subdivision: an inserted vertex on
// every original edge, then every original face quadrangulated, each phase announced.
// Returns the vertex inserted on each original edge, indexed by edge index.
std::vector<Vertex> quad_split(Ops& ops);

}  // namespace dgp::reference::subdivision
