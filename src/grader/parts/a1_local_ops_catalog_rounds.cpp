// Handle-choice rounds (issue: "a catalog that catches every rule"): a hand-made test's one
// operation runs again on side-by-side copies of its input, each copy with another choice
// of the stored halfedges that touch the operated element, all in one task.

#include <algorithm>

#include "grader/parts/a1_local_ops_catalog.h"
#include "grader/parts/a1_local_ops_run_operation.h"
#include "mesh/builder.h"
#include "mesh/geometry.h"
#include "mesh/soup.h"

namespace dgp::grader::entries {
namespace {

// The stored-halfedge choices of one operation on `mesh`, each a list to rotate through.
struct Choices {
  std::vector<std::vector<Halfedge>> vertices;  // per interior vertex: its candidates
  std::vector<std::vector<Halfedge>> faces;     // per face whose halfedge may rotate
  std::vector<Halfedge> edges;                  // edges whose orientation is swapped
  std::size_t rotations() const {
    std::size_t n = 1;
    for (const auto& list : vertices) n = std::max(n, list.size());
    for (const auto& list : faces) n = std::max(n, list.size());
    return n;
  }
};

bool holds(const std::vector<Face>& faces, Face f) {
  return !f.is_null() && std::find(faces.begin(), faces.end(), f) != faces.end();
}

// The faces next to the operated edge, or the operated face and its edge neighbours.
std::vector<Face> region(Halfedge h, bool face_op) {
  std::vector<Face> faces;
  auto add = [&](Face f) {
    if (!f.is_null() && !holds(faces, f)) faces.push_back(f);
  };
  add(h.face());
  if (!face_op) add(h.twin().face());
  if (face_op)
    for (Halfedge g : h.face().halfedges()) add(g.twin().face());
  return faces;
}

Choices choices_for(const Mesh& mesh, const OperationSpec& op) {
  std::string why;
  const std::optional<Index> located = locate_halfedge(mesh, op.from, op.to, 1e-12, why);
  if (!located) throw InvalidInput("handle rounds: " + why);
  const Halfedge h = mesh.halfedge(*located);
  const bool face_op = takes_face(op.op);
  const std::vector<Face> faces = region(h, face_op);
  Choices choices;
  std::vector<Vertex> seen;
  for (Face f : faces) {
    if (!(face_op && f == h.face())) {  // the runner fixes the operated face's halfedge
      std::vector<Halfedge> loop;
      for (Halfedge g : f.halfedges()) loop.push_back(g);
      choices.faces.push_back(loop);
    }
    for (Vertex v : f.vertices()) {
      if (v.is_boundary() || std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
      seen.push_back(v);
      std::vector<Halfedge> touching;
      for (Halfedge o : v.outgoing())
        if (holds(faces, o.face()) || holds(faces, o.twin().face())) touching.push_back(o);
      choices.vertices.push_back(touching);
    }
  }
  if (face_op) {
    for (Halfedge g : h.face().halfedges()) choices.edges.push_back(g.edge().halfedge());
  } else {
    choices.edges.push_back(h.edge().halfedge());
  }
  return choices;
}

struct Base {
  Mesh mesh;
  OperationSpec op;
  Choices choices;
  glm::dvec3 step{0.0};  // copy r sits at r * step
  std::size_t rounds() const { return 2 * choices.rotations(); }
};

Base base_of(const MeshMaker& make_mesh, const OperationMaker& make_operations,
             std::uint64_t seed) {
  Base base{canonical(make_mesh(seed)), {}, {}, {}};
  const std::vector<OperationSpec> ops = make_operations(base.mesh, seed);
  if (ops.size() != 1) throw InvalidInput("handle rounds: the test must have one operation");
  base.op = ops.front();
  base.choices = choices_for(base.mesh, base.op);
  const BoundingBox box = bounding_box(base.mesh);
  base.step = {2 * box.diagonal() + 1, 0, 0};
  return base;
}

HandleChoice choice(ElementKind kind, Halfedge h, const glm::dvec3& offset) {
  return {kind, h.vertex().position() + offset, h.tip().position() + offset};
}

// Round r: each vertex and face takes its (r mod M)-th choice; rounds M..2M-1 run the
// edges the other way.
OperationSpec round_operation(const Base& base, std::size_t r) {
  const std::size_t m = base.choices.rotations();
  const glm::dvec3 offset = double(r) * base.step;
  OperationSpec op = base.op;
  op.from += offset, op.to += offset;
  for (Halfedge e : base.choices.edges)
    op.handles.push_back(choice(ElementKind::Edge, r < m ? e : e.twin(), offset));
  for (const auto& list : base.choices.vertices)
    op.handles.push_back(choice(ElementKind::Vertex, list[(r % m) % list.size()], offset));
  for (const auto& list : base.choices.faces)
    op.handles.push_back(choice(ElementKind::Face, list[(r % m) % list.size()], offset));
  return op;
}

Mesh side_by_side(const Base& base) {
  const PolygonSoup one = to_soup(base.mesh);
  PolygonSoup all;
  for (std::size_t r = 0; r < base.rounds(); ++r) {
    const Index first = Index(all.positions.size());
    for (const glm::dvec3& p : one.positions) all.positions.push_back(p + double(r) * base.step);
    for (std::size_t f = 0; f < one.n_faces(); ++f) {
      std::vector<Index> face;
      for (Index v : one.face(f)) face.push_back(first + v);
      all.add_face(std::span(face.data(), face.size()));
    }
  }
  return mesh_from_soup(all);
}

}  // namespace

TestCase with_handle_rounds(TestCase test) {
  const MeshMaker make_mesh = test.make_mesh;
  const OperationMaker make_operations = local_ops_spec(test).make_operations;
  test.make_mesh = [=](std::uint64_t seed) {
    return side_by_side(base_of(make_mesh, make_operations, seed));
  };
  local_ops_spec(test).make_operations = [=](const Mesh&, std::uint64_t seed) {
    const Base base = base_of(make_mesh, make_operations, seed);
    std::vector<OperationSpec> ops;
    for (std::size_t r = 0; r < base.rounds(); ++r) ops.push_back(round_operation(base, r));
    return ops;
  };
  return test;
}

}  // namespace dgp::grader::entries
