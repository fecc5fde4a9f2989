#pragma once
// Shared by the journal tests: a bit-for-bit State of a mesh, a grid built through the
// setters, random edits through the setters, and recorded random runs.

#include <algorithm>
#include <cstring>
#include <ostream>
#include <random>
#include <unordered_map>
#include <vector>

#include "journal/journal.h"
#include "mesh/mesh.h"

namespace dgp::test {

// Every record of a mesh and its live counts, compared bit for bit.
struct State {
  std::vector<HalfedgeRecord> halfedges;
  std::vector<Index> vertex_halfedge, face_halfedge;
  std::vector<glm::dvec3> positions;
  std::size_t live_vertices = 0, live_edges = 0, live_faces = 0;
  bool operator==(const State& o) const {
    return halfedges == o.halfedges && vertex_halfedge == o.vertex_halfedge &&
           face_halfedge == o.face_halfedge && positions.size() == o.positions.size() &&
           std::memcmp(positions.data(), o.positions.data(),
                       positions.size() * sizeof(glm::dvec3)) == 0 &&
           live_vertices == o.live_vertices && live_edges == o.live_edges &&
           live_faces == o.live_faces;
  }
};
inline std::ostream& operator<<(std::ostream& out, const State& s) {
  return out << "slots (" << s.vertex_halfedge.size() << ", " << s.halfedges.size() / 2 << ", "
             << s.face_halfedge.size() << "), live V" << s.live_vertices << " E" << s.live_edges
             << " F" << s.live_faces;
}

inline State state_of(const Mesh& m) {
  State s;
  for (Index h = 0; h < m.halfedge_slots(); ++h) s.halfedges.push_back(m.halfedge_record(h));
  for (Index v = 0; v < m.vertex_slots(); ++v) s.vertex_halfedge.push_back(m.vertex_halfedge(v));
  for (Index f = 0; f < m.face_slots(); ++f) s.face_halfedge.push_back(m.face_halfedge(f));
  s.positions = m.positions();
  s.live_vertices = m.n_vertices(), s.live_edges = m.n_edges(), s.live_faces = m.n_faces();
  return s;
}

// A triangulated nx * ny grid with its boundary loop linked, built through the setters.
inline Mesh grid_mesh(int nx, int ny) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.new_vertex({double(i) / nx, double(j) / ny, 0.0});
  std::unordered_map<std::uint64_t, Index> halfedge_of;  // (from << 32 | to) -> halfedge
  auto halfedge = [&](Index a, Index b) {
    if (auto it = halfedge_of.find(std::uint64_t(a) << 32 | b); it != halfedge_of.end())
      return m.halfedge(it->second);
    Halfedge h = m.new_edge(m.vertex(a), m.vertex(b));
    halfedge_of[std::uint64_t(a) << 32 | b] = h.index();
    halfedge_of[std::uint64_t(b) << 32 | a] = h.twin().index();
    return h;
  };
  auto triangle = [&](Index a, Index b, Index c) {
    const Face f = m.new_face();
    const Halfedge hs[3] = {halfedge(a, b), halfedge(b, c), halfedge(c, a)};
    for (int k = 0; k < 3; ++k) {
      hs[k].set_next(hs[(k + 1) % 3]);
      hs[k].set_face(f);
      hs[k].vertex().set_halfedge(hs[k]);
    }
    f.set_halfedge(hs[0]);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Index v00 = Index(j * (nx + 1) + i), v01 = v00 + Index(nx + 1);
      triangle(v00, v00 + 1, v01 + 1);
      triangle(v00, v01 + 1, v01);
    }
  std::vector<Index> boundary_out(m.vertex_slots(), kNoIndex);
  for (Halfedge h : m.halfedges())
    if (h.is_boundary()) boundary_out[h.vertex().index()] = h.index();
  for (Halfedge h : m.halfedges())
    if (h.is_boundary()) {
      h.set_next(m.halfedge(boundary_out[h.tip().index()]));
      h.vertex().set_halfedge(h);
    }
  return m;
}

// --- tiny edits through the setter API. They keep next a permutation and twins paired,
// which is all these tests need: the journal records records, valid mesh or not. ---

inline bool is_triangle(Halfedge h) { return !h.is_boundary() && h.next().next().next() == h; }

// Flips the edge between two triangles; false (nothing written) when it cannot.
inline bool flip(Edge e) {
  const Halfedge h = e.halfedge(), t = h.twin();
  if (!is_triangle(h) || !is_triangle(t)) return false;
  const Halfedge h1 = h.next(), h2 = h1.next(), t1 = t.next(), t2 = t1.next();
  const Vertex a = h.vertex(), b = t.vertex(), c = h2.vertex(), d = t2.vertex();
  if (c == d) return false;
  for (Halfedge g : c.outgoing())
    if (g.tip() == d) return false;
  const Face f0 = h.face(), f1 = t.face();
  h.set_vertex(d), t.set_vertex(c);
  h.set_next(h2), h2.set_next(t1), t1.set_next(h);
  t.set_next(t2), t2.set_next(h1), h1.set_next(t);
  t1.set_face(f0), h1.set_face(f1);
  f0.set_halfedge(h), f1.set_halfedge(t);
  if (a.halfedge() == h) a.set_halfedge(t1);
  if (b.halfedge() == t) b.set_halfedge(h1);
  return true;
}

// Glues a new triangle (new vertex, 2 new edges, new face) onto boundary halfedge b.
inline Vertex add_ear(Mesh& m, Halfedge b) {
  const Halfedge p = b.prev(), n = b.next();
  const Vertex a = b.vertex(), c = b.tip();
  const Vertex w = m.new_vertex(0.5 * (a.position() + c.position()) + glm::dvec3(0, 0, 0.25));
  const Halfedge cw = m.new_edge(c, w), wa = m.new_edge(w, a);
  const Face f = m.new_face();
  b.set_next(cw), cw.set_next(wa), wa.set_next(b);
  for (Halfedge h : {b, cw, wa}) h.set_face(f);
  f.set_halfedge(b);
  p.set_next(wa.twin()), wa.twin().set_next(cw.twin()), cw.twin().set_next(n);
  w.set_halfedge(cw.twin());
  if (a.halfedge() == b) a.set_halfedge(wa.twin());
  return w;
}

// Erases face f; its halfedges become a boundary loop.
inline void punch_hole(Mesh& m, Face f) {
  const Halfedge start = f.halfedge();
  Halfedge h = start;
  do {
    h.set_face(Face());
    h.vertex().set_halfedge(h);
    h = h.next();
  } while (h != start);
  m.erase(f);
}

// A random live element of `kind` accepted by `ok`, or kNoIndex after 64 misses.
template <class Ok>
inline Index pick(const Mesh& m, std::mt19937_64& rng, ElementKind kind, Ok ok) {
  const std::size_t n = m.slots(kind);
  for (int tries = 0; n > 0 && tries < 64; ++tries) {
    const Index i = Index(rng() % n);
    if (!m.is_erased(kind, i) && ok(i)) return i;
  }
  return kNoIndex;
}

// One random edit, deterministic given the mesh's records and rng; returns its focus.
inline ElementRef random_edit(Mesh& m, std::mt19937_64& rng) {
  const auto any = [](Index) { return true; };
  const auto linked_boundary = [&](Index h) {
    return m.halfedge_record(h).face == kNoIndex && m.halfedge_record(h).next != kNoIndex;
  };
  const auto dangling = [&](Index e) { return m.halfedge_record(2 * e).next == kNoIndex; };
  const auto isolated = [&](Index v) { return m.vertex_halfedge(v) == kNoIndex; };
  const int what = int(rng() % 8);
  if (what <= 2) {
    const Index e = pick(m, rng, ElementKind::Edge, any);
    if (e != kNoIndex && flip(m.edge(e))) return {ElementKind::Edge, e};
  } else if (what == 3) {
    if (Index b = pick(m, rng, ElementKind::Halfedge, linked_boundary); b != kNoIndex)
      return {ElementKind::Vertex, add_ear(m, m.halfedge(b)).index()};
  } else if (what == 4 && m.n_faces() > 8) {
    const Index f = pick(m, rng, ElementKind::Face, any);
    if (f != kNoIndex) return punch_hole(m, m.face(f)), ElementRef{ElementKind::Face, f};
  } else if (what == 5) {
    const Index a = pick(m, rng, ElementKind::Vertex, any),
                b = pick(m, rng, ElementKind::Vertex, any);
    if (a != kNoIndex && b != kNoIndex && a != b)
      return {ElementKind::Edge, m.new_edge(m.vertex(a), m.vertex(b)).edge().index()};
  } else if (what == 6) {
    if (Index e = pick(m, rng, ElementKind::Edge, dangling); e != kNoIndex)
      return m.erase(m.edge(e)), ElementRef{ElementKind::Edge, e};
    if (Index v = pick(m, rng, ElementKind::Vertex, isolated); v != kNoIndex)
      return m.erase(m.vertex(v)), ElementRef{ElementKind::Vertex, v};
    return {ElementKind::Vertex, m.new_vertex({double(rng() % 7), 0.0, 1.0}).index()};
  }
  const Index v = pick(m, rng, ElementKind::Vertex, any);  // fallback: move a vertex
  m.vertex(v).set_position(m.vertex(v).position() + glm::dvec3(0.0, 0.0, 0.01 * double(rng() % 9)));
  return {ElementKind::Vertex, v};
}

inline StepKind random_kind(std::mt19937_64& rng) {
  const int r = int(rng() % 10);
  return r == 0 ? StepKind::Phase : r == 1 ? StepKind::Iteration : StepKind::Operation;
}

// Makes `steps` random steps of 1-3 edits (with `gc`, sometimes a garbage collection
// instead) and returns the state after each; the start state is not included.
inline std::vector<State> run_random(Mesh& m, Journal* journal, std::uint64_t seed, int steps,
                                     bool gc, void (*after_step)() = nullptr) {
  std::mt19937_64 rng(seed);
  std::vector<State> states;
  for (int k = 0; k < steps; ++k) {
    if (gc && rng() % 16 == 0) {
      m.garbage_collection();  // the journal commits it as its own step
    } else {
      const int edits = 1 + int(rng() % 3);
      ElementRef focus{};
      for (int e = 0; e < edits; ++e) focus = random_edit(m, rng);
      const StepKind kind = random_kind(rng);
      if (journal) journal->commit("edit " + std::to_string(k), kind, {focus});
    }
    states.push_back(state_of(m));
    if (after_step) after_step();
  }
  return states;
}

// The states of a recorded run: [k] is the state after step k, [0] the start.
inline std::vector<State> recorded_states(Mesh& m, Journal& journal, std::uint64_t seed, int steps,
                                          bool gc) {
  std::vector<State> states{state_of(m)};
  for (State& s : run_random(m, &journal, seed, steps, gc)) states.push_back(std::move(s));
  return states;
}

}  // namespace dgp::test
