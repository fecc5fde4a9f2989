#pragma once
// Input generators for the catalog: primitives, scenes, jittered meshes, small hand-made
// meshes for refusal cases, edge predicates. A1's operation choosers and random sequences
// are parts/a1_local_ops_generators.h.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "assignment/track.h"
#include "grader/catalog.h"

namespace dgp::grader {

// A copy of `mesh` whose vertices moved by at most `fraction` of their shortest edge.
Mesh jittered(Mesh mesh, double fraction, std::uint64_t seed);
// scenes/NAME (an .off file of the source tree). \throw IOError when unreadable.
Mesh scene(const std::string& name);

// Small hand-made meshes for refusal cases.
Mesh single_triangle();
Mesh pillow();               // two triangles glued along their boundary: every flip has c == d
Mesh starred_icosahedron();  // an icosahedron with one face split 1-to-3 (a link-condition case)
Mesh quad_with_chord();      // a quad whose opposite corners 0 and 2 are joined outside it
Mesh hexagon_fan();          // a hexagon surrounded by triangles
// A pentagon (v0 v1 v2 v3 v4) and a triangle (v1 v0 v4) glued along v0v1 and v4v0: flipping
// v0v1 would put v4 twice into the pentagon (flip rule 4); v0 has degree 2.
Mesh pentagon_and_ear();
// A closed mesh of four polygons in which the two faces of edge v0v1 also share v2, away
// from that edge (dissolve refuses it), and neither end of v0v1 has degree 2.
Mesh faces_sharing_a_corner();
// A 3x3 quad grid with one interior edge cut in two: its middle vertex has degree 2.
Mesh quad_grid_with_degree2_vertex();
// A 4x4 quad grid with every other quad cut into two triangles.
Mesh partly_triangulated_grid();
// A quad pillow (two quads glued along all four edges) with one quad cut into two
// triangles by its diagonal v0v2: collapsing v0v1 would leave a triangle pillow.
Mesh cut_quad_pillow();
Mesh octahedron();
// A closed mesh where the triangle (v0 v1 v2) of edge v0v1 has a pentagon across both of its
// other edges (collapse rule 6).
Mesh triangle_inside_pentagon();
// A hexagon (v0 .. v5) closed by two quads that share its chord v0v3: collapsing v0v3
// would put the merged vertex twice into the hexagon (collapse rule 7).
Mesh hexagon_with_outer_chord();

// The mesh as the runner will read it from an OBJ file: packed, rebuilt from its soup.
Mesh canonical(const Mesh& mesh);

// Edge predicates.
bool is_interior_edge(Edge e);  // not boundary, neither endpoint on the boundary
bool touches_boundary(Edge e);  // interior edge with an endpoint on the boundary
bool is_boundary_edge(Edge e);

}  // namespace dgp::grader
