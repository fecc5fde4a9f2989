// Which contract rule refuses an operation (src/grader/parts/a1_local_ops_refusal_rules.h),
// for the judge's feedback. Hidden like the reference: the conditions are the solution's.
// Each check mirrors a numbered rule of src/assignment/local_ops.h;
// a1_local_ops_refusal_rules_test checks that this names a rule exactly when the reference
// refuses.
#include <vector>

#include "grader/parts/a1_local_ops_refusal_rules.h"

namespace dgp::grader {
namespace {

bool is_triangle_side(Halfedge h) { return !h.is_boundary() && h.next().next().next() == h; }

bool face_has_corner(Halfedge h, Vertex v) {
  Halfedge g = h;
  do {
    if (g.vertex() == v) return true;
    g = g.next();
  } while (g != h);
  return false;
}

bool joined(Vertex a, Vertex b) {
  for (Halfedge h : a.outgoing())
    if (h.tip() == b) return true;
  return false;
}

int flip_rule(Halfedge h) {
  const Halfedge t = h.twin();
  if (h.is_boundary() || t.is_boundary()) return 1;
  const Vertex c = h.next().tip(), d = t.next().tip();
  if (c == d) return 2;
  if (joined(c, d)) return 3;
  if (face_has_corner(h, d) || face_has_corner(t, c)) return 4;
  return 0;
}

Vertex apex(Halfedge s) { return is_triangle_side(s) ? s.next().tip() : Vertex{}; }

bool is_lone_triangle(Halfedge s) {
  return is_triangle_side(s) && s.next().twin().is_boundary() && s.prev().twin().is_boundary();
}

bool glues_face_to_itself(Halfedge s) {
  if (!is_triangle_side(s)) return false;
  const Face x = s.next().twin().face(), y = s.prev().twin().face();
  return x == y && !x.is_null();
}

bool link_fails(Vertex a, Vertex b, Vertex vl, Vertex vr) {
  for (Vertex w : b.neighbors())
    if (w != vl && w != vr && joined(a, w)) return true;
  return false;
}

// Rule 5: the closed part of the mesh around e has at most 2 + (triangles next to e)
// faces, so that after each vanishing triangle takes a face with it two faces are left.
bool leaves_pillow(Halfedge h) {
  const Halfedge t = h.twin();
  if (h.is_boundary() || t.is_boundary()) return false;
  const std::size_t most = 2 + std::size_t(is_triangle_side(h)) + std::size_t(is_triangle_side(t));
  std::vector<Face> seen = {h.face()};
  for (std::size_t k = 0; k < seen.size(); ++k) {
    Halfedge g = seen[k].halfedge();
    do {
      if (g.twin().is_boundary()) return false;  // not closed
      const Face next = g.twin().face();
      bool known = false;
      for (Face f : seen) known = known || f == next;
      if (!known) {
        if (seen.size() == most) return false;  // too many faces to end as a pillow
        seen.push_back(next);
      }
      g = g.next();
    } while (g != seen[k].halfedge());
  }
  return true;
}

bool face_holds_both(Halfedge h) {
  const Vertex a = h.vertex(), b = h.tip();
  const Face f = h.face(), g = h.twin().face();
  for (Halfedge o : a.outgoing()) {
    const Face p = o.face();
    if (p.is_null() || p == f || p == g || is_triangle_side(o)) continue;
    if (face_has_corner(o, b)) return true;
  }
  return false;
}

int collapse_rule(Halfedge h) {
  const Halfedge t = h.twin();
  const Vertex a = h.vertex(), b = h.tip();
  const Vertex vl = apex(h), vr = apex(t);
  if (is_lone_triangle(h) || is_lone_triangle(t)) return 1;
  if (!vl.is_null() && vl == vr) return 2;
  if (link_fails(a, b, vl, vr)) return 3;
  if (a.is_boundary() && b.is_boundary() && !h.edge().is_boundary()) return 4;
  if (leaves_pillow(h)) return 5;
  if (glues_face_to_itself(h) || glues_face_to_itself(t)) return 6;
  if (face_holds_both(h)) return 7;
  return 0;
}

int split_rule(Halfedge h) {
  const Halfedge t = h.twin();
  if (!is_triangle_side(h) || !is_triangle_side(t)) return 0;
  return h.next().tip() == t.next().tip() ? 1 : 0;
}

int triangulate_rule(Halfedge h0) {
  const Vertex v = h0.vertex();
  const Vertex skip1 = h0.tip(), skip2 = h0.prev().vertex();
  for (Vertex w : v.neighbors())
    if (w != skip1 && w != skip2 && face_has_corner(h0, w)) return 1;
  return 0;
}

int dissolve_rule(Halfedge h) {
  const Halfedge t = h.twin();
  if (h.is_boundary() || t.is_boundary()) return 1;
  const Vertex a = h.vertex(), b = h.tip();
  if (h.face() == t.face()) return 2;
  Halfedge g = h;
  do {
    const Vertex v = g.vertex();
    if (v != a && v != b && face_has_corner(t, v)) return 2;
    g = g.next();
  } while (g != h);
  return 0;
}

}  // namespace

int refusal_rule(const Mesh& mesh, LocalOp op, Index h) {
  const Halfedge halfedge = mesh.halfedge(h);
  const std::string_view name = op->name;
  if (name == "flip_edge") return flip_rule(halfedge);
  if (name == "split_edge") return split_rule(halfedge);
  if (name == "collapse_edge") return collapse_rule(halfedge);
  if (name == "triangulate_face") return triangulate_rule(halfedge);
  if (name == "dissolve_edge") return dissolve_rule(halfedge);
  return 0;  // extrude refuses nothing; collapse_face's rules are unnumbered
}

}  // namespace dgp::grader
