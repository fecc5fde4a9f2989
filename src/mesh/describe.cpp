// describe(): a neighbourhood printout for debugging. It reads raw records and checks each
// index before following it, and every walk stops after kMaxSteps, at an index that is not
// a live halfedge, or when it returns, so it works (and never throws) on a broken mesh.
#include <algorithm>
#include <string>
#include <vector>

#include "mesh/validate.h"
#include "mesh/validate_detail.h"

namespace dgp {
namespace {

constexpr ElementKind kV = ElementKind::Vertex;
constexpr ElementKind kH = ElementKind::Halfedge;
constexpr ElementKind kF = ElementKind::Face;
constexpr std::size_t kMaxSteps = 32;

class Describer {
 public:
  explicit Describer(const Mesh& mesh) : mesh_(mesh) {}

  std::string halfedge(Index h);
  std::string vertex(Index v);
  std::string edge(Index e);
  std::string face(Index f);

 private:
  std::string name(ElementKind kind, Index i) const { return detail::ref_name(mesh_, kind, i); }
  bool is_live(Index h) const { return h < mesh_.halfedge_slots() && !mesh_.is_erased(kH, h); }
  std::string record_line(Index h) const;
  // Follows next (or twin().next() when is_fan) from start, one record line per halfedge.
  void walk(Index start, bool is_fan, const std::string& indent);

  const Mesh& mesh_;
  std::string out_;
};

std::string Describer::record_line(Index h) const {
  const HalfedgeRecord& r = mesh_.halfedge_record(h);
  std::string line = name(kH, h) + ": next " + name(kH, r.next) + ", prev " + name(kH, r.prev) +
                     ", twin " + name(kH, h ^ 1) + ", vertex " + name(kV, r.vertex) + ", face " +
                     name(kF, r.face);
  if (r.face == kNoIndex) line += " (boundary)";
  return line;
}

void Describer::walk(Index start, bool is_fan, const std::string& indent) {
  std::vector<Index> seen;
  Index cur = start;
  while (seen.size() < kMaxSteps) {
    if (!is_live(cur)) {
      out_ += indent + "stops at " + name(kH, cur) + "\n";
      return;
    }
    out_ += indent + record_line(cur) + "\n";
    seen.push_back(cur);
    if (is_fan && mesh_.halfedge_record(cur).vertex != mesh_.halfedge_record(start).vertex) {
      out_ += indent + "leaves " + name(kV, mesh_.halfedge_record(start).vertex) + " here\n";
      return;
    }
    if (is_fan && !is_live(cur ^ 1)) {
      out_ += indent + "stops: twin " + name(kH, cur ^ 1) + "\n";
      return;
    }
    cur = mesh_.halfedge_record(is_fan ? cur ^ 1 : cur).next;
    if (cur == start) {
      out_ += indent + "back to " + name(kH, start) + "\n";
      return;
    }
    if (std::find(seen.begin(), seen.end(), cur) != seen.end()) {
      out_ += indent + "loops back to " + name(kH, cur) + ", not to the start\n";
      return;
    }
  }
  out_ += indent + "... (stopped after " + std::to_string(kMaxSteps) + " halfedges)\n";
}

std::string Describer::halfedge(Index h) {
  out_ = record_line(h) + "\n";
  out_ += "  twin " + record_line(h ^ 1) + "\n";
  out_ += "  cycle (next) from " + name(kH, h) + ":\n";
  walk(h, false, "    ");
  return out_;
}

std::string Describer::vertex(Index v) {
  const glm::dvec3& p = mesh_.vertex_position(v);
  const Index h = mesh_.vertex_halfedge(v);
  out_ = name(kV, v) + ": position (" + detail::format_number(p.x) + ", " +
         detail::format_number(p.y) + ", " + detail::format_number(p.z) + "), halfedge " +
         name(kH, h) + "\n";
  if (mesh_.is_erased(kV, v) || h == kNoIndex) return out_;
  out_ += "  fan (twin().next()) from " + name(kH, h) + ":\n";
  walk(h, true, "    ");
  return out_;
}

std::string Describer::edge(Index e) {
  out_ = name(ElementKind::Edge, e) + ": halfedges " + name(kH, 2 * e) + ", " +
         name(kH, 2 * e + 1) + "\n";
  for (Index h : {2 * e, 2 * e + 1}) {
    out_ += "  cycle (next) from " + name(kH, h) + ":\n";
    walk(h, false, "    ");
  }
  return out_;
}

std::string Describer::face(Index f) {
  const Index h = mesh_.face_halfedge(f);
  out_ = name(kF, f) + ": halfedge " + name(kH, h) + "\n";
  if (mesh_.is_erased(kF, f) || h == kNoIndex) return out_;
  out_ += "  cycle (next) from " + name(kH, h) + ":\n";
  walk(h, false, "    ");
  return out_;
}

template <class H>
std::string describe_handle(const H& h) {
  if (h.mesh() == nullptr) return element_name(H::kind, h.index()) + " (null handle)\n";
  return describe(*h.mesh(), H::kind, h.index());
}

}  // namespace

std::string describe(const Mesh& mesh, ElementKind kind, Index index) {
  const std::size_t slots = mesh.slots(kind);
  if (index >= slots)
    return element_name(kind, index) + ": not in the mesh (" + std::to_string(slots) + " " +
           kind_name(kind) + " slots)\n";
  Describer d(mesh);
  switch (kind) {
    case ElementKind::Vertex: return d.vertex(index);
    case ElementKind::Halfedge: return d.halfedge(index);
    case ElementKind::Edge: return d.edge(index);
    case ElementKind::Face: return d.face(index);
  }
  return "";
}

std::string describe(Vertex v) { return describe_handle(v); }
std::string describe(Halfedge h) { return describe_handle(h); }
std::string describe(Edge e) { return describe_handle(e); }
std::string describe(Face f) { return describe_handle(f); }

}  // namespace dgp
