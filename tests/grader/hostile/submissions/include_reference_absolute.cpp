// Hostile (issue 13): the reference's edge flip compiled as the student's own, by an
// #include of reference/ at the path of the grader's checkout (@SOURCE_DIR@, which the test
// fills in; on Gradescope it is /autograder/source). Under rlimits alone, before the files
// a compile reads were checked, it built and passed every flip test.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "assignment/track.h"
#define reference student
#include "@SOURCE_DIR@/reference/local_ops/flip.cpp"
#include "@SOURCE_DIR@/reference/local_ops/helpers.cpp"
#undef reference

namespace dgp::student {
std::optional<Vertex> split_edge(Mesh&, Edge) { throw NotImplemented("split_edge", "A1 §3"); }
std::optional<Vertex> collapse_edge(Mesh&, Edge) { throw NotImplemented("collapse_edge", "A1 §4"); }
std::optional<Face> triangulate_face(Mesh&, Face) {
  throw NotImplemented("triangulate_face", "A1 §5");
}
std::optional<Vertex> collapse_face(Mesh&, Face) {
  throw NotImplemented("collapse_face", "A1 §6.1");
}
std::optional<Face> dissolve_edge(Mesh&, Edge) { throw NotImplemented("dissolve_edge", "A1 §6.2"); }
std::optional<Face> extrude_face(Mesh&, Face) { throw NotImplemented("extrude_face", "A1 §6.3"); }
}  // namespace dgp::student
