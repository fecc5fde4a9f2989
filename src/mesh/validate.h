#pragma once
// The invariant validator. validate() walks the raw arrays (not the circulators), so it
// works on a broken mesh, and lists every violation up to a cap, each naming the element,
// the invariant and a one-line explanation.
//
// Example: if (auto report = validate(mesh); !report.ok()) std::cerr << report.summary();

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace dgp {

enum class Invariant {
  IndexRange,        // a record refers to an index outside its array, or is unset
  ErasedReference,   // a live record refers to an erased element
  TwinErased,        // one halfedge of an edge is erased and its twin is not
  NextPrev,          // prev(next(h)) == h and next(prev(h)) == h
  NextCycle,         // following next from h comes back to h
  FaceDegree,        // a face's cycle has at least 3 halfedges
  FaceCycle,         // every halfedge of a face's cycle points to that face
  FaceHalfedge,      // a face's halfedge points back to the face
  FaceSimple,        // a face does not visit a vertex twice
  HalfedgeOrigin,    // h.next().vertex() == h.twin().vertex()
  VertexHalfedge,    // a vertex's halfedge starts at that vertex
  VertexFan,         // the fan twin().next() around v visits exactly the halfedges from v
  BoundaryGap,       // at most one boundary gap around a vertex
  BoundaryHalfedge,  // a boundary vertex stores its outgoing boundary halfedge
  BoundaryLoop,      // next of a boundary halfedge is a boundary halfedge
  IsolatedVertex,    // a vertex without halfedges (unless allowed)
  DuplicateEdge,     // two edges join the same two vertices
  FinitePosition,    // positions are finite
  ZeroAreaFace,      // geometric tier (warning)
  FoldedFaces,       // geometric tier (warning): neighbouring faces fold onto each other
};
const char* invariant_name(Invariant invariant);  // stable kebab-case id: "next-cycle"

enum class Severity { Error, Warning };

struct Violation {
  ElementKind kind;
  Index index;
  Invariant invariant;
  Severity severity = Severity::Error;
  std::string explanation;        // one line, e.g. "next(h80) = h81 but prev(h81) = h12"
  std::string to_string() const;  // "h80: next-prev: next(h80) = h81 but prev(h81) = h12"
};

struct ValidateOptions {
  bool allow_isolated_vertices = false;
  std::size_t max_violations = 100;  // violations beyond this are counted, not listed
};

struct ValidationReport {
  std::vector<Violation> violations;
  std::size_t total = 0;  // all found, including those beyond the cap
  bool ok() const;        // no Error-severity violation
  std::size_t errors() const;
  std::string summary() const;  // one line per listed violation, then "... and N more"
};

// All connectivity invariants of the whole mesh [O(V + H + F)].
ValidationReport validate(const Mesh& mesh, const ValidateOptions& options = {});

// Elements to check locally; validate_local also checks their immediate neighbours.
// Example: validate_local(mesh, {.edges = {e.index()}})  (the "= {}" keeps -Wextra quiet)
struct LocalRegion {
  std::vector<Index> vertices = {};
  std::vector<Index> halfedges = {};
  std::vector<Index> edges = {};
  std::vector<Index> faces = {};
};

// The same checks restricted to a region and its one-ring [O(size of the neighbourhood)].
ValidationReport validate_local(const Mesh& mesh, const LocalRegion& region,
                                const ValidateOptions& options = {});

struct GeometryOptions {
  double min_area = 1e-12;          // relative to the squared mean edge length
  double fold_angle_degrees = 170;  // dihedral bend beyond which neighbours count as folded
  std::size_t max_violations = 100;
};

// Geometric tier: zero-area faces and folded neighbouring faces, as warnings.
ValidationReport validate_geometry(const Mesh& mesh, const GeometryOptions& options = {});

// A neighbourhood printout for debugging; reads raw records, so it works on broken meshes.
std::string describe(const Mesh& mesh, ElementKind kind, Index index);
std::string describe(Vertex v);
std::string describe(Halfedge h);
std::string describe(Edge e);
std::string describe(Face f);

}  // namespace dgp
