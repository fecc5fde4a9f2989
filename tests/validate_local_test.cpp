// Protects validate_local (it sees a broken local operation at the touched element and
// stays in its region), the validator's robustness (seeded random corruption never crashes
// or hangs it, and what surely breaks an invariant is reported), validate_geometry and
// describe(). A hidden [.slow] case times validate() on a 1M-face mesh.
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/primitives.h"
#include "validate_test_support.h"

using namespace dgp;
using namespace dgp::validate_test;

namespace {

// Flips the interior edge e of a triangle mesh through the setters, leaving out write number
// `skip` (or none, with -1), as a student's flip might.
void flip(Edge e, int skip) {
  const Halfedge h = e.halfedge(), t = h.twin();
  const Halfedge hn = h.next(), hp = hn.next(), tn = t.next(), tp = tn.next();
  const Vertex a = h.vertex(), b = t.vertex(), c = hp.vertex(), d = tp.vertex();
  const Face f0 = h.face(), f1 = t.face();
  const std::vector<std::function<void()>> writes = {
      [&] { h.set_vertex(c); },
      [&] { t.set_vertex(d); },
      [&] { h.set_next(tp); },
      [&] { tp.set_next(hn); },
      [&] { hn.set_next(h); },
      [&] { t.set_next(hp); },
      [&] { hp.set_next(tn); },
      [&] { tn.set_next(t); },
      [&] { tp.set_face(f0); },
      [&] { hp.set_face(f1); },
      [&] { f0.set_halfedge(h); },
      [&] { f1.set_halfedge(t); },
      [&] {
        if (a.halfedge() == h) a.set_halfedge(tn);
      },
      [&] {
        if (b.halfedge() == t) b.set_halfedge(hn);
      },
  };
  for (int i = 0; i < int(writes.size()); ++i)
    if (i != skip) writes[std::size_t(i)]();
}

}  // namespace

TEST_CASE("validate_local catches a flip that forgot one write, given the edge",
          "[validate][local]") {
  const Mesh base = triangle_grid(4);
  int interior = 0, broken = 0;
  for (Index e = 0; e < base.n_edges(); ++e) {
    if (base.edge(e).is_boundary()) continue;
    ++interior;
    for (int skip = -1; skip < 14; ++skip) {
      Mesh m = base;
      flip(m.edge(e), skip);
      const ValidationReport whole = validate(m), local = validate_local(m, {.edges = {e}});
      INFO("e" << e << " skipping write " << skip << "\nvalidate:\n"
               << whole.summary() << "validate_local:\n"
               << local.summary());
      CHECK(local.ok() == whole.ok());
      if (skip == -1) CHECK(whole.total == 0);
      if (skip >= 0 && skip < 8) CHECK_FALSE(local.ok());  // set_vertex and set_next
      broken += !whole.ok();
    }
  }
  CHECK(interior == 40);
  CHECK(broken >= interior * 10);
}

TEST_CASE("validate_local reports only what lies in its region", "[validate][local]") {
  Mesh m = triangle_grid(8);  // vertex (i, j) is 9 j + i
  const Index near = 10, far = 9 * 6 + 6, untouched = 9 * 1 + 6, cell_5_2 = 2 * (8 * 2 + 5);
  m.vertex(near).set_halfedge(m.vertex(near + 1).halfedge());
  m.vertex(far).set_position({std::nan(""), 0, 0});
  const ValidationReport whole = validate(m);
  INFO(whole.summary());
  CHECK(names(whole, Invariant::VertexHalfedge, kV, near));
  CHECK(names(whole, Invariant::FinitePosition, kV, far));

  const ValidationReport local = validate_local(m, {.vertices = {near}});
  INFO(local.summary());
  CHECK(names(local, Invariant::VertexHalfedge, kV, near));
  CHECK_FALSE(names(local, Invariant::FinitePosition, kV, far));
  CHECK(local.total == 1);
  CHECK(validate_local(m, {.vertices = {untouched}, .faces = {cell_5_2}}).total == 0);

  SECTION("a region naming elements the mesh does not have") {
    const ValidationReport r = validate_local(m, {{9999}, {kNoIndex}, {kErased}, {12345}});
    CHECK(r.total == 4);
    CHECK(only(r, Invariant::IndexRange));
    CHECK(names(r, Invariant::IndexRange, kE, kErased));
  }
  SECTION("an hourglass is seen when the region reaches both sheets") {
    PolygonSoup soup = tetrahedron_soup();
    for (glm::dvec3 p : {glm::dvec3(-1, 0, 0), {0, -1, 0}, {0, 0, -1}}) soup.positions.push_back(p);
    for (auto f : {std::vector<Index>{0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 6, 5}}) soup.add_face(f);
    Mesh hourglass = raw_mesh(soup);
    CHECK(names(validate_local(hourglass, {.vertices = {0, 1, 4}}), Invariant::VertexFan, kV, 0));
  }
}

namespace {

Index random_index(std::mt19937_64& rng, std::size_t slots) {
  switch (rng() % 6) {
    case 3: return kNoIndex;
    case 4: return kErased;
    case 5: return Index(slots + rng() % 3);
    default: return slots == 0 ? 0 : Index(rng() % slots);
  }
}

template <class H>
H random_live(const Mesh& m, std::mt19937_64& rng) {
  std::vector<H> live;
  for (Index i = 0; i < m.slots(H::kind); ++i)
    if (!m.is_erased(H::kind, i)) live.push_back(H(const_cast<Mesh*>(&m), i));
  return live.empty() ? H() : live[rng() % live.size()];
}

// One random write, raw (restore_*) or through a setter / erase with live arguments (which
// checked builds require). Touched elements go to `region`.
void corrupt(Mesh& m, std::mt19937_64& rng, LocalRegion& region) {
  const Index h = Index(rng() % m.halfedge_slots()), v = Index(rng() % m.vertex_slots());
  const Index f = Index(rng() % std::max<std::size_t>(m.face_slots(), 1));
  const Halfedge lh = random_live<Halfedge>(m, rng), lg = random_live<Halfedge>(m, rng);
  const Vertex lv = random_live<Vertex>(m, rng);
  const Face lf = random_live<Face>(m, rng);
  switch (rng() % 10) {
    case 0:
    case 1:
    case 2: {
      HalfedgeRecord r = m.halfedge_record(h);
      Index* fields[] = {&r.next, &r.prev, &r.vertex, &r.face};
      const std::size_t slots[] = {m.halfedge_slots(), m.halfedge_slots(), m.vertex_slots(),
                                   m.face_slots()};
      const std::size_t k = rng() % 4;
      *fields[k] = random_index(rng, slots[k]);
      m.restore_halfedge(h, r);
      return region.halfedges.push_back(h);
    }
    case 3: {
      const glm::dvec3 p = rng() % 4 ? m.vertex_position(v) : glm::dvec3(std::nan(""));
      m.restore_vertex(v, random_index(rng, m.halfedge_slots()), p);
      return region.vertices.push_back(v);
    }
    case 4:
      if (m.face_slots() > 0) m.restore_face(f, random_index(rng, m.halfedge_slots()));
      return region.faces.push_back(f);
    case 5:
      if (rng() % 3 == 0 && lv) return m.erase(lv), region.vertices.push_back(lv.index());
      if (rng() % 2 == 0 && lf) return m.erase(lf), region.faces.push_back(lf.index());
      if (lh) region.edges.push_back(lh.edge().index()), m.erase(lh.edge());
      return;
    default:
      if (!lh || !lg || !lv) return;
      region.halfedges.insert(region.halfedges.end(), {lh.index(), lg.index()});
      region.vertices.push_back(lv.index());
      if (lf) region.faces.push_back(lf.index());
      switch (rng() % 5) {
        case 0: return lh.set_next(lg);
        case 1: return lh.set_vertex(lv);
        case 2: return lh.set_face(rng() % 3 ? lf : Face());
        case 3: return lv.set_halfedge(lg);
        default:
          if (lf) lf.set_halfedge(lg);
      }
  }
}

LocalRegion everything(const Mesh& m) {
  LocalRegion all;
  for (Index v = 0; v < m.vertex_slots(); ++v) all.vertices.push_back(v);
  for (Index h = 0; h < m.halfedge_slots(); ++h) all.halfedges.push_back(h);
  for (Index f = 0; f < m.face_slots(); ++f) all.faces.push_back(f);
  return all;
}

bool is_finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Changes that always break an invariant of a valid mesh: a halfedge record rewritten, an
// element erased that was in use, a position made non-finite. `erased`: something was.
bool is_surely_broken(const Mesh& before, const Mesh& after, bool& erased) {
  auto newly_erased = [&](ElementKind kind, Index i) {
    return after.is_erased(kind, i) && !before.is_erased(kind, i);
  };
  erased = false;
  for (Index v = 0; v < before.vertex_slots(); ++v) erased |= newly_erased(kV, v);
  for (Index h = 0; h < before.halfedge_slots(); ++h) erased |= newly_erased(kH, h);
  for (Index f = 0; f < before.face_slots(); ++f) erased |= newly_erased(kF, f);
  if (erased) return true;
  for (Index v = 0; v < before.vertex_slots(); ++v)
    if (!before.is_erased(kV, v) && !is_finite(after.vertex_position(v))) return true;
  for (Index h = 0; h < before.halfedge_slots(); ++h)
    if (!before.is_erased(kH, h) && !(before.halfedge_record(h) == after.halfedge_record(h)))
      return true;
  return false;
}

}  // namespace

TEST_CASE("the validator never crashes or hangs on randomly corrupted meshes", "[validate][fuzz]") {
  const std::vector<Mesh> bases = {tetrahedron_mesh(),
                                   triangle_grid(3),
                                   quad_grid(2),
                                   mesh_from_soup(grid_soup(2, 1, true)),
                                   cube(),
                                   tetrahedron_with_garbage()};
  const std::uint64_t first_seed = 0x5eed0000;
  int broken = 0;
  for (std::uint64_t trial = 0; trial < 900; ++trial) {
    const std::uint64_t seed = first_seed + trial;
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    Mesh m = bases[trial % bases.size()];
    const std::size_t writes = 1 + rng() % 4;
    LocalRegion touched;
    for (std::size_t i = 0; i < writes; ++i) corrupt(m, rng, touched);

    const ValidationReport whole = validate(m);
    INFO(whole.summary());
    CHECK(whole.total >= whole.violations.size());
    bool erased = false;
    if (is_surely_broken(bases[trial % bases.size()], m, erased)) {
      CHECK_FALSE(whole.ok());
      ++broken;
    }
    CHECK(validate_local(m, everything(m)).ok() == whole.ok());  // a second implementation
    const ValidationReport local = validate_local(m, touched);
    INFO("validate_local:\n" << local.summary());
    if (writes == 1 && !whole.ok() && !erased) CHECK_FALSE(local.ok());
    CHECK(validate_geometry(m).total <= m.face_slots() + m.edge_slots());
    for (Index h : touched.halfedges) CHECK_NOTHROW(describe(m, kH, h));
    for (Index v : touched.vertices) CHECK_NOTHROW(describe(m, kV, v));
    for (Index f : touched.faces) CHECK_NOTHROW(describe(m, kF, f));
    CHECK_NOTHROW(describe(m, kE, Index(rng() % m.edge_slots())));
  }
  CHECK(broken > 600);
}

TEST_CASE("validate_geometry warns of zero-area and folded faces", "[validate][geometry]") {
  SECTION("a zero-area triangle") {
    PolygonSoup soup;
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
    soup.add_face({0, 1, 2}), soup.add_face({1, 3, 2});
    const Mesh m = mesh_from_soup(soup);
    const ValidationReport r = validate_geometry(m);
    INFO(r.summary());
    CHECK(validate(m).ok());
    CHECK(r.total == 1);
    CHECK(names(r, Invariant::ZeroAreaFace, kF, 1));
    CHECK(r.violations.at(0).severity == Severity::Warning);
    CHECK(r.ok());
    CHECK(r.errors() == 0);
  }
  SECTION("two triangles folded onto each other, and the same pair flat") {
    for (double z : {0.001, -0.001}) {
      PolygonSoup soup;
      soup.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 0.9, z}};
      soup.add_face({0, 1, 2}), soup.add_face({1, 0, 3});
      const Mesh m = mesh_from_soup(soup);
      const ValidationReport r = validate_geometry(m);
      INFO(r.summary());
      CHECK(r.total == 1);
      CHECK(names(r, Invariant::FoldedFaces, kE, find_halfedge(m, 0, 1).edge().index()));
      CHECK(validate_geometry(m, {.fold_angle_degrees = 180}).total == 0);
      soup.positions[3] = {0.5, -1, 0};
      CHECK(validate_geometry(mesh_from_soup(soup)).total == 0);
    }
  }
}

TEST_CASE("describe prints the neighbourhood from raw records", "[validate][describe]") {
  Mesh m = tetrahedron_mesh();
  const Halfedge h = m.face(0).halfedge();
  SECTION("a halfedge: its record, its twin's and its face cycle") {
    const std::string s = describe(h);
    INFO(s);
    CHECK_THAT(s, Catch::StartsWith(to_string(h) + ": next " + to_string(h.next())));
    CHECK_THAT(s, Catch::Contains("twin " + to_string(h.twin()) + ": next "));
    CHECK_THAT(s, Catch::Contains(to_string(h.next().next()) + ": next " + to_string(h)));
    CHECK_THAT(s, Catch::Contains("face f0") && Catch::Contains("back to " + to_string(h)));
  }
  SECTION("a vertex: position, halfedge and fan; an edge; a face") {
    const std::string s = describe(m.vertex(1));
    INFO(s);
    CHECK_THAT(s, Catch::StartsWith("v1: position (1, 0, 0), halfedge "));
    for (Halfedge g : m.vertex(1).outgoing())
      CHECK_THAT(s, Catch::Contains(to_string(g) + ": next"));
    CHECK_THAT(describe(m.edge(2)), Catch::StartsWith("e2: halfedges h4, h5"));
    CHECK_THAT(describe(m.face(3)), Catch::Contains(to_string(m.face(3).halfedge()) + ": next"));
  }
  SECTION("erased, unset, out of range and looping records on a broken mesh") {
    const Halfedge in_f1 = m.face(1).halfedge();
    m.erase(m.face(1));
    CHECK_THAT(describe(m, kF, 1), Catch::StartsWith("f1(erased): halfedge"));
    CHECK_THAT(describe(in_f1), Catch::Contains("face f1(erased)"));
    const Halfedge fresh = m.new_edge(m.vertex(0), m.vertex(1));
    CHECK_THAT(describe(fresh), Catch::Contains("next h-, prev h-"));
    const Halfedge b = h.next(), c = b.next();
    HalfedgeRecord r = m.halfedge_record(b.index());
    r.next = 4000;
    m.restore_halfedge(b.index(), r);
    CHECK_THAT(describe(h), Catch::Contains("stops at h4000(out of range)"));
    r.next = c.index();
    m.restore_halfedge(b.index(), r);
    c.set_next(b);
    CHECK_THAT(describe(h), Catch::Contains("loops back to " + to_string(b)));
    CHECK_THAT(describe(m, kH, 999), Catch::Contains("h999: not in the mesh"));
    CHECK_THAT(describe(Vertex()), Catch::Contains("null handle"));
  }
}

TEST_CASE("validate a 1M-face triangle grid (timing)", "[.slow][validate]") {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto t0 = Clock::now();
  const Mesh m = mesh_from_soup(grid_soup(708, 707, true));
  std::cout << "built " << m.n_faces() << " faces in " << seconds(t0) << " s\n";
  REQUIRE(m.n_faces() >= 1000000);
  t0 = Clock::now();
  const ValidationReport r = validate(m);
  std::cout << "validate: " << seconds(t0) << " s\n";
  CHECK(r.ok());
  t0 = Clock::now();
  (void)validate_geometry(m);
  std::cout << "validate_geometry: " << seconds(t0) << " s\n";
  std::mt19937_64 rng(1);
  t0 = Clock::now();
  std::size_t total = 0;
  for (int i = 0; i < 10000; ++i)
    total += validate_local(m, {.vertices = {Index(rng() % m.n_vertices())}}).total;
  std::cout << "validate_local of one vertex: " << seconds(t0) / 10000 * 1e6 << " us\n";
  CHECK(total == 0);
}
