// Protects the step journal: undo/redo/seek restore every record bit for bit, allocation
// and erasure inside steps, garbage collection as a step, navigation by step kind, the redo
// future dropped by a new commit, memory proportional to what changed, and a Reader that
// seeks in another thread while the writer commits.
#include "journal/journal.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <ostream>
#include <random>
#include <thread>
#include <unordered_map>

#include <catch2/catch.hpp>

#include "mesh/errors.h"

using namespace dgp;

namespace {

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
std::ostream& operator<<(std::ostream& out, const State& s) {
  return out << "slots (" << s.vertex_halfedge.size() << ", " << s.halfedges.size() / 2 << ", "
             << s.face_halfedge.size() << "), live V" << s.live_vertices << " E" << s.live_edges
             << " F" << s.live_faces;
}

State state_of(const Mesh& m) {
  State s;
  for (Index h = 0; h < m.halfedge_slots(); ++h) s.halfedges.push_back(m.halfedge_record(h));
  for (Index v = 0; v < m.vertex_slots(); ++v) s.vertex_halfedge.push_back(m.vertex_halfedge(v));
  for (Index f = 0; f < m.face_slots(); ++f) s.face_halfedge.push_back(m.face_halfedge(f));
  s.positions = m.positions();
  s.live_vertices = m.n_vertices(), s.live_edges = m.n_edges(), s.live_faces = m.n_faces();
  return s;
}

// A triangulated nx * ny grid with its boundary loop linked, built through the setters.
Mesh grid_mesh(int nx, int ny) {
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

bool is_triangle(Halfedge h) { return !h.is_boundary() && h.next().next().next() == h; }

// Flips the edge between two triangles; false (nothing written) when it cannot.
bool flip(Edge e) {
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
Vertex add_ear(Mesh& m, Halfedge b) {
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
void punch_hole(Mesh& m, Face f) {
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
Index pick(const Mesh& m, std::mt19937_64& rng, ElementKind kind, Ok ok) {
  const std::size_t n = m.slots(kind);
  for (int tries = 0; n > 0 && tries < 64; ++tries) {
    const Index i = Index(rng() % n);
    if (!m.is_erased(kind, i) && ok(i)) return i;
  }
  return kNoIndex;
}

// One random edit, deterministic given the mesh's records and rng; returns its focus.
ElementRef random_edit(Mesh& m, std::mt19937_64& rng) {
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

StepKind random_kind(std::mt19937_64& rng) {
  const int r = int(rng() % 10);
  return r == 0 ? StepKind::Phase : r == 1 ? StepKind::Iteration : StepKind::Operation;
}

// Makes `steps` random steps of 1-3 edits (with `gc`, sometimes a garbage collection
// instead) and returns the state after each; the start state is not included.
std::vector<State> run_random(Mesh& m, Journal* journal, std::uint64_t seed, int steps, bool gc,
                              void (*after_step)() = nullptr) {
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
std::vector<State> recorded_states(Mesh& m, Journal& journal, std::uint64_t seed, int steps,
                                   bool gc) {
  std::vector<State> states{state_of(m)};
  for (State& s : run_random(m, &journal, seed, steps, gc)) states.push_back(std::move(s));
  return states;
}

}  // namespace

TEST_CASE("undo and redo restore every record bit for bit", "[journal][undo]") {
  Mesh m = grid_mesh(4, 4);
  const State start = state_of(m);
  Journal journal(m);
  std::vector<State> states{start};
  auto commit = [&](const char* label) {
    journal.commit(label, StepKind::Operation);
    states.push_back(state_of(m));
  };
  m.vertex(6).set_position({0.3, 0.2, 0.1});
  commit("move v6");
  REQUIRE(flip(m.edge(10)));
  commit("flip e10");
  add_ear(m, m.boundary_loops().at(0));
  commit("ear");
  punch_hole(m, m.face(7));
  commit("hole f7");
  for (int k = 0; k < 5; ++k) m.vertex(12).set_position({0.0, 0.0, double(k)});
  commit("move v12 five times");
  m.erase(m.new_edge(m.vertex(0), m.vertex(24)).edge());
  m.erase(m.new_vertex({9, 9, 9}));
  commit("allocate and erase");
  REQUIRE(journal.size() == 6);

  SECTION("a record written many times in a step keeps its first before-image") {
    const StepPtr step = journal.step(5);
    REQUIRE(step->delta.vertices().size() == 1);
    CHECK(step->delta.vertices()[0].before.position == start.positions[12]);
    CHECK(step->delta.vertices()[0].after.position == glm::dvec3(0, 0, 4));
  }
  SECTION("undo all the way gives the initial records, redo gives the final ones") {
    while (journal.undo()) {
    }
    CHECK(journal.cursor() == 0);
    CHECK(state_of(m) == start);
    CHECK(state_of(journal.initial()) == start);
    while (journal.redo()) {
    }
    CHECK(journal.cursor() == 6);
    CHECK(state_of(m) == states.back());
  }
  SECTION("each undo and redo lands on the state recorded there") {
    for (std::size_t k = states.size() - 1; k > 0; --k) {
      REQUIRE(journal.undo());
      CHECK(state_of(m) == states[k - 1]);
    }
    CHECK_FALSE(journal.undo());
    for (std::size_t k = 1; k < states.size(); ++k) {
      REQUIRE(journal.redo());
      CHECK(state_of(m) == states[k]);
    }
    CHECK_FALSE(journal.redo());
  }
}

TEST_CASE("a large step saves each record once, with its first before-image", "[journal][undo]") {
  Mesh m = grid_mesh(10, 10);
  const State start = state_of(m);
  Journal journal(m);
  for (int pass = 0; pass < 3; ++pass)
    for (Index v = 0; v < 100; ++v) m.vertex(v).set_position({double(pass), double(v), 0.0});
  journal.commit("move 100 vertices three times", StepKind::Operation);
  const StepDelta& delta = journal.step(1)->delta;
  REQUIRE(delta.vertices().size() == 100);
  for (const auto& image : delta.vertices()) {
    CHECK(image.before.position == start.positions[image.index]);
    CHECK(image.after.position == glm::dvec3(2.0, double(image.index), 0.0));
  }
  journal.undo();
  CHECK(state_of(m) == start);
}

TEST_CASE("seek reaches every recorded state, for the writer and a reader", "[journal][seek]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  INFO("seed " << seed);
  Mesh m = grid_mesh(6, 5);
  Journal journal(m);
  const std::vector<State> states = recorded_states(m, journal, seed, 150, true);
  REQUIRE(journal.size() == 150);
  std::vector<std::size_t> order(states.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Journal::Reader reader(journal);
  for (std::size_t k : order) {
    INFO("step " << k);
    journal.seek(k);
    CHECK(journal.cursor() == k);
    CHECK(state_of(m) == states[k]);
    reader.seek(k);
    CHECK(reader.cursor() == k);
    CHECK(state_of(reader.mesh()) == states[k]);
  }
  CHECK_THROWS_AS(journal.seek(151), InvalidInput);
  reader.seek(10'000);  // a reader clamps
  CHECK(reader.cursor() == 150);
}

TEST_CASE("allocation and erasure inside steps", "[journal][allocation]") {
  Mesh m = grid_mesh(2, 2);
  const State start = state_of(m);
  const Sizes before = sizes_of(m);
  Journal journal(m);

  SECTION("allocated records have only after-images and vanish on undo") {
    add_ear(m, m.boundary_loops().at(0));
    journal.commit("ear", StepKind::Operation);
    const State after = state_of(m);
    const StepDelta& delta = journal.step(1)->delta;
    CHECK(delta.before() == before);
    CHECK(delta.after() == Sizes{before.vertices + 1, before.edges + 2, before.faces + 1});
    std::size_t allocated = 0;
    for (const auto& image : delta.halfedges()) allocated += image.index >= 2 * before.edges;
    CHECK(allocated == 4);
    CHECK(delta.faces().size() == 1);  // only the new face
    journal.undo();
    CHECK(sizes_of(m) == before);
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == after);
  }
  SECTION("erasure changes live counts, not slots, and undo revives") {
    const Halfedge dangling = m.new_edge(m.vertex(0), m.vertex(8));
    const Vertex lone = m.new_vertex({5, 5, 5});
    journal.commit("allocate", StepKind::Operation);
    const State allocated = state_of(m);
    m.erase(dangling.edge());
    m.erase(lone);
    punch_hole(m, m.face(3));
    journal.commit("erase", StepKind::Operation);
    const State erased = state_of(m);
    CHECK(m.n_edges() == allocated.live_edges - 1);
    CHECK(m.n_vertices() == allocated.live_vertices - 1);
    CHECK(m.n_faces() == allocated.live_faces - 1);
    CHECK(sizes_of(m) == journal.step(1)->delta.after());
    journal.undo();
    CHECK(state_of(m) == allocated);
    journal.undo();
    CHECK(state_of(m) == start);
    journal.seek(2);
    CHECK(state_of(m) == erased);
  }
  SECTION("an element allocated and erased in one step") {
    m.erase(m.new_vertex({1, 2, 3}));
    journal.commit("born erased", StepKind::Operation);
    CHECK(m.vertex_slots() == before.vertices + 1);
    CHECK(m.n_vertices() == start.live_vertices);
    const State after = state_of(m);
    journal.undo();
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == after);
  }
}

TEST_CASE("garbage collection is a recorded step, undone and redone", "[journal][gc]") {
  Mesh m = grid_mesh(3, 3);
  std::vector<State> states{state_of(m)};
  Journal journal(m);
  punch_hole(m, m.face(2));
  m.erase(m.new_vertex({4, 4, 4}));
  journal.commit("hole", StepKind::Operation);
  states.push_back(state_of(m));
  m.vertex(5).set_position({0.5, 0.5, 0.5});  // left pending: committed before the collection
  states.push_back(state_of(m));
  m.garbage_collection();
  states.push_back(state_of(m));
  REQUIRE(journal.size() == 3);
  CHECK(journal.step(2)->kind == StepKind::Explicit);
  const StepPtr gc = journal.step(3);
  CHECK(gc->kind == StepKind::GarbageCollection);
  const std::size_t edges = states[0].halfedges.size() / 2;
  CHECK(gc->delta.before() == Sizes{17, edges, 18});
  CHECK(gc->delta.after() == Sizes{16, edges, 17});
  CHECK_FALSE(journal.has_pending_changes());

  journal.undo();
  CHECK(state_of(m) == states[2]);  // erased slots are back, erased counts too
  journal.redo();
  CHECK(state_of(m) == states[3]);

  SECTION("edits after the collection; the writer and a reader seek across it both ways") {
    std::vector<State> later = recorded_states(m, journal, 7, 40, false);
    states.insert(states.end(), later.begin() + 1, later.end());
    REQUIRE(states.size() == journal.size() + 1);
    Journal::Reader reader(journal);
    for (std::size_t k : {43, 0, 3, 2, 43, 1, 4, 3}) {
      INFO("step " << k);
      journal.seek(k);
      reader.seek(k);
      CHECK(state_of(m) == states[k]);
      CHECK(state_of(reader.mesh()) == states[k]);
    }
  }
}

TEST_CASE("next and previous move by step kind", "[journal][navigation]") {
  Mesh m = grid_mesh(2, 2);
  Journal journal(m);
  using K = StepKind;
  const K kinds[] = {K::Phase, K::Operation, K::Operation, K::Iteration, K::Operation,
                     K::Phase, K::Operation, K::Iteration, K::Operation};
  for (K kind : kinds) {
    m.vertex(4).set_position(m.vertex(4).position() + glm::dvec3(0, 0, 1));
    journal.commit(step_kind_name(kind), kind);
  }
  journal.seek(0);
  Journal::Reader reader(journal);
  // Each move: kind, forward?, expected cursor after (unchanged when there is none).
  struct Move {
    K kind;
    bool forward;
    std::size_t cursor;
    bool found;
  };
  const Move moves[] = {
      {K::Phase, true, 1, true},
      {K::Phase, true, 6, true},
      {K::Phase, true, 6, false},
      {K::Iteration, true, 8, true},
      {K::Phase, false, 6, true},
      {K::Operation, false, 5, true},
      {K::Iteration, false, 4, true},
      {K::Phase, false, 1, true},
      {K::Phase, false, 1, false},
      {K::Operation, true, 2, true},
      {K::GarbageCollection, true, 2, false},
      {K::Explicit, false, 2, false},
  };
  for (const Move& move : moves) {
    INFO(step_kind_name(move.kind) << (move.forward ? " forward" : " back"));
    const bool found = move.forward ? journal.next(move.kind) : journal.previous(move.kind);
    CHECK(found == move.found);
    CHECK(journal.cursor() == move.cursor);
    CHECK(m.vertex(4).position().z == double(move.cursor));
    const bool reader_found = move.forward ? reader.next(move.kind) : reader.previous(move.kind);
    CHECK(reader_found == move.found);
    CHECK(reader.cursor() == move.cursor);
    CHECK(reader.mesh().vertex(4).position().z == double(move.cursor));
  }
  CHECK(journal.size() == 9);  // navigation committed nothing
}

TEST_CASE("committing after undo drops the redo future", "[journal][future]") {
  Mesh m = grid_mesh(3, 2);
  Journal journal(m);
  const std::vector<State> states = recorded_states(m, journal, 11, 5, false);
  Journal::Reader reader(journal);
  reader.seek(5);
  const std::size_t bytes_before = journal.bytes();
  const std::size_t dropped = journal.step(4)->bytes() + journal.step(5)->bytes();
  journal.undo();
  journal.undo();
  m.vertex(0).set_position({-1, -1, -1});
  CHECK(journal.commit("new future", StepKind::Operation) == 4);
  const StepPtr added = journal.step(4);
  CHECK(journal.size() == 4);
  CHECK(journal.bytes() == bytes_before - dropped + added->bytes());
  CHECK_FALSE(journal.redo());
  CHECK(added->label == "new future");
  const State new_end = state_of(m);
  journal.seek(3);
  CHECK(state_of(m) == states[3]);

  SECTION("a reader on a dropped step walks back over it first") {
    reader.seek(4);
    CHECK(reader.cursor() == 4);
    CHECK(reader.size() == 4);
    CHECK(state_of(reader.mesh()) == new_end);
    CHECK(reader.current() == added.get());
  }
}

TEST_CASE("pending changes: committed before navigation, or discarded", "[journal][pending]") {
  Mesh m = grid_mesh(2, 2);
  const State start = state_of(m);
  Journal journal(m);
  CHECK_FALSE(journal.has_pending_changes());

  SECTION("discarding puts records and sizes back without a step") {
    m.vertex(3).set_position({7, 7, 7});
    add_ear(m, m.boundary_loops().at(0));
    CHECK(journal.has_pending_changes());
    journal.discard_pending();
    CHECK_FALSE(journal.has_pending_changes());
    CHECK(journal.size() == 0);
    CHECK(state_of(m) == start);
  }
  SECTION("an allocation alone is a pending change") {
    m.new_face();
    CHECK(journal.has_pending_changes());
  }
  SECTION("undo commits pending changes as an explicit step, then undoes it") {
    m.vertex(3).set_position({7, 7, 7});
    const State moved = state_of(m);
    CHECK(journal.undo());
    CHECK(journal.size() == 1);
    CHECK(journal.cursor() == 0);
    CHECK(journal.step(1)->kind == StepKind::Explicit);
    CHECK(journal.step(1)->label == "uncommitted changes");
    CHECK(state_of(m) == start);
    journal.redo();
    CHECK(state_of(m) == moved);
  }
}

TEST_CASE("steps carry label, kind, focus and validation status", "[journal][step]") {
  Mesh m = grid_mesh(2, 2);
  Journal journal(m);
  REQUIRE(flip(m.edge(2)));
  const std::vector<ElementRef> focus{{ElementKind::Edge, 2}};
  journal.commit("flip e2", StepKind::Operation, focus, StepStatus::Invalid, "next-cycle at h8");
  journal.commit("phase: smoothing", StepKind::Phase);  // a marker: an empty delta
  const StepPtr step = journal.step(1);
  CHECK(step->label == "flip e2");
  CHECK(step->kind == StepKind::Operation);
  CHECK(step->focus == focus);
  CHECK(step->status == StepStatus::Invalid);
  CHECK(step->message == "next-cycle at h8");
  CHECK(journal.step(2)->delta.records() == 0);
  CHECK_THROWS_AS(journal.step(0), InvalidInput);
  CHECK_THROWS_AS(journal.step(3), InvalidInput);
  CHECK(std::string(step_kind_name(StepKind::GarbageCollection)) == "garbage collection");
  CHECK(std::string(step_status_name(StepStatus::Valid)) == "valid");

  Journal::Reader reader(journal);
  CHECK(reader.current() == nullptr);
  reader.seek(1);
  REQUIRE(reader.current() != nullptr);
  CHECK(reader.current()->label == "flip e2");
  CHECK(&reader.step(1) == step.get());
  CHECK_THROWS_AS(reader.step(3), InvalidInput);
}

TEST_CASE("memory grows with what changed, not with mesh size", "[journal][bytes]") {
  Mesh m = grid_mesh(224, 224);  // 100,352 faces
  REQUIRE(m.n_faces() > 100'000);
  Journal journal(m);
  CHECK(journal.bytes() == 0);
  for (Index v : {10u, 500u, 20'000u, 30'000u, 50'000u}) m.vertex(v).set_position({1, 2, 3});
  journal.commit("move 5", StepKind::Operation);
  const StepPtr step = journal.step(1);
  CHECK(step->delta.records() == 5);
  CHECK(step->bytes() == sizeof(Step) + 5 * sizeof(RecordImage<VertexRecord>));
  CHECK(journal.bytes() == step->bytes());

  REQUIRE(flip(m.edge(30'001)));
  journal.commit("flip", StepKind::Operation, {{ElementKind::Edge, 30'001}});
  const StepDelta& delta = journal.step(2)->delta;
  CHECK(delta.halfedges().size() == 6);
  CHECK(delta.faces().size() == 2);
  CHECK(delta.vertices().size() <= 2);
  CHECK(journal.step(2)->bytes() < 1024);
}

TEST_CASE("a reader seeks in another thread while the writer commits", "[journal][thread]") {
  // The writer records run A (300 steps), goes back to step 200 and records run B (150
  // steps), dropping A's last 100. The expected states are computed first, without a journal.
  const std::uint64_t seed = 21;
  INFO("seed " << seed);
  const Mesh start = grid_mesh(8, 8);
  Mesh scratch = start;
  std::vector<State> a{state_of(scratch)};
  for (State& s : run_random(scratch, nullptr, seed, 200, true)) a.push_back(std::move(s));
  Mesh fork = scratch;
  for (State& s : run_random(scratch, nullptr, seed + 1, 100, true)) a.push_back(std::move(s));
  const std::vector<State> b = run_random(fork, nullptr, seed + 2, 150, true);  // steps 201..350

  Mesh m = start;
  Journal journal(m);
  std::atomic<bool> done{false};
  std::size_t seeks = 0, mismatches = 0;
  bool final_ok = false;
  std::thread reader_thread([&] {  // no Catch2 assertions here: they are not thread-safe
    Journal::Reader reader(journal);
    std::mt19937_64 rng(seed);
    auto check = [&] {
      const std::size_t k = reader.cursor();
      const State s = state_of(reader.mesh());
      const bool ok = (k <= 300 && s == a[k]) || (k > 200 && k <= 350 && s == b[k - 201]);
      mismatches += !ok;
      ++seeks;
    };
    while (!done.load()) {
      const std::size_t n = reader.available(), r = rng() % 4;
      if (r == 0) reader.seek(n);
      if (r == 1) reader.seek(rng() % (n + 1));
      if (r == 2) reader.next(StepKind::Phase);
      if (r == 3) reader.previous(StepKind::Operation);
      mismatches += journal.bytes() == 0 && n > 0;
      check();
    }
    reader.seek(std::size_t(-1));
    check();
    final_ok = reader.cursor() == 350 && state_of(reader.mesh()) == b.back();
  });
  const auto pause = [] { std::this_thread::sleep_for(std::chrono::microseconds(40)); };
  run_random(m, &journal, seed, 200, true, pause);
  run_random(m, &journal, seed + 1, 100, true, pause);
  journal.seek(200);
  run_random(m, &journal, seed + 2, 150, true, pause);
  done = true;
  reader_thread.join();
  CHECK(state_of(m) == b.back());
  CHECK(journal.size() == 350);
  CHECK(seeks > 1);
  CHECK(mismatches == 0);
  CHECK(final_ok);
}

TEST_CASE("a reader's touched() lists each rewritten element once", "[journal][touched]") {
  Mesh m = grid_mesh(3, 3);
  Journal journal(m);
  m.vertex(5).set_position({1, 1, 1});
  m.vertex(5).set_position({2, 1, 1});
  journal.commit("move", StepKind::Operation);
  REQUIRE(flip(m.edge(8)));
  journal.commit("flip", StepKind::Operation);
  const Index ear = add_ear(m, m.boundary_loops().at(0)).index();
  journal.commit("ear", StepKind::Operation);

  using Refs = std::vector<ElementRef>;
  const auto less = [](ElementRef x, ElementRef y) {
    return std::pair(int(x.kind), x.index) < std::pair(int(y.kind), y.index);
  };
  const auto sorted = [&](Refs refs) { return std::sort(refs.begin(), refs.end(), less), refs; };
  // The distinct elements of the given steps' images that exist in `mesh`.
  const auto expected = [&](std::initializer_list<std::size_t> steps, const Mesh& mesh) {
    Refs refs;
    auto add = [&](ElementKind kind, Index i) {
      if (i < mesh.slots(kind)) refs.push_back({kind, i});
    };
    for (std::size_t k : steps) {
      const StepDelta& d = journal.step(k)->delta;
      for (const auto& image : d.halfedges()) add(ElementKind::Halfedge, image.index);
      for (const auto& image : d.vertices()) add(ElementKind::Vertex, image.index);
      for (const auto& image : d.faces()) add(ElementKind::Face, image.index);
    }
    refs = sorted(refs);
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    return refs;
  };
  Journal::Reader reader(journal);
  reader.seek(1);
  CHECK(reader.touched() == Refs{{ElementKind::Vertex, 5}});
  reader.seek(3);
  CHECK(sorted(reader.touched()) == expected({2, 3}, reader.mesh()));
  CHECK(std::count(reader.touched().begin(), reader.touched().end(),
                   ElementRef{ElementKind::Vertex, ear}) == 1);
  reader.seek(0);
  CHECK(sorted(reader.touched()) == expected({1, 2, 3}, reader.mesh()));
  for (ElementRef e : reader.touched()) CHECK(e.index < reader.mesh().slots(e.kind));
  reader.seek(0);
  CHECK(reader.touched().empty());
}

TEST_CASE("a journal attaches as the mesh's only observer and detaches", "[journal][attach]") {
  Mesh m = grid_mesh(1, 1);
  {
    Journal journal(m);
    CHECK(m.observer() == &journal);
    CHECK_THROWS_AS(Journal(m), InvalidInput);
    CHECK(m.observer() == &journal);
  }
  CHECK(m.observer() == nullptr);
  Journal again(m);
  CHECK(m.observer() == &again);
}

// Hidden: run with `journal_test "[.slow]"`, ideally in a release build.
TEST_CASE("seeking 10,000 steps back and forth on a 100k-face mesh", "[journal][.slow]") {
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  const Mesh start = grid_mesh(224, 224);
  constexpr int kSteps = 10'000;
  // The same seeded random flips without and with a journal: the recording overhead.
  const auto run = [&](Mesh& m, Journal* journal) {
    std::mt19937_64 rng(5);
    const auto t0 = Clock::now();
    for (int k = 0; k < kSteps;) {
      const Index e = Index(rng() % m.edge_slots());
      if (!flip(m.edge(e))) continue;
      ++k;
      if (journal) journal->commit("flip", StepKind::Operation, {{ElementKind::Edge, e}});
    }
    return ms_since(t0);
  };
  Mesh plain = start, m = start;
  const double plain_ms = run(plain, nullptr);
  Journal journal(m);
  const double recorded_ms = run(m, &journal);
  const State end = state_of(m), initial = state_of(start);
  REQUIRE(end == state_of(plain));

  auto t0 = Clock::now();
  journal.seek(0);
  const double writer_back = ms_since(t0);
  t0 = Clock::now();
  journal.seek(kSteps);
  const double writer_forth = ms_since(t0);
  CHECK(state_of(m) == end);
  Journal::Reader reader(journal);
  reader.seek(kSteps);  // first seek also copies the step list
  t0 = Clock::now();
  reader.seek(0);
  const double reader_back = ms_since(t0);
  CHECK(state_of(reader.mesh()) == initial);
  t0 = Clock::now();
  reader.seek(kSteps);
  const double reader_forth = ms_since(t0);
  CHECK(state_of(reader.mesh()) == end);
  WARN("flips: " << plain_ms << " ms plain, " << recorded_ms << " ms recorded; journal "
                 << journal.bytes() / 1024 << " KiB; writer seek back " << writer_back
                 << " ms, forth " << writer_forth << " ms; reader back " << reader_back
                 << " ms, forth " << reader_forth << " ms (" << reader.touched().size()
                 << " touched)");
#if defined(NDEBUG) && !defined(DGP_CHECKED) && !defined(__SANITIZE_ADDRESS__)
  CHECK(writer_back + writer_forth < 50.0);
  CHECK(reader_back + reader_forth < 50.0);
#endif
}
