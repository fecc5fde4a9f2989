// GeometryCache: after any sequence of seeks, the incrementally updated arrays equal a
// fresh rebuild, and a single step dirties only a small part of them.

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "mesh/primitives.h"
#include "viewer/core/geometry_cache.h"
#include "viewer/core/highlight.h"
#include "viewer/core/session.h"

using namespace dgp;
using namespace dgp::viewer;

namespace {

bool near(const float* a, const float* b, float tolerance) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(a[i] - b[i]) > tolerance) return false;
  }
  return true;
}

bool same_vertex(const SurfaceVertex& a, const SurfaceVertex& b) {
  // Normals are summed in another order by the two paths: equal within float rounding.
  return near(a.position, b.position, 0) && near(a.normal, b.normal, 1e-5f) &&
         near(a.bary, b.bary, 0) && a.color == b.color;
}

// Compares every face's triangles and every halfedge's and vertex's entries.
void check_equal(const GeometryCache& incremental, const GeometryCache& rebuilt, const Mesh& mesh) {
  for (Index f = 0; f < mesh.face_slots(); ++f) {
    const auto a = incremental.face_triangles(f), b = rebuilt.face_triangles(f);
    INFO("face " << f);
    // A face that outgrew its block may hold more (blank) triangles in the incremental cache.
    REQUIRE(a.size() >= b.size());
    bool same = true;
    for (std::size_t i = 0; i < b.size(); ++i) same = same && same_vertex(a[i], b[i]);
    for (std::size_t i = b.size(); i < a.size(); ++i) same = same && a[i].color[3] == 0;
    CHECK(same);
  }
  REQUIRE(incremental.lines().size() == rebuilt.lines().size());
  bool lines = true;
  for (std::size_t i = 0; i < rebuilt.lines().size(); ++i) {
    lines = lines && near(incremental.lines()[i].position, rebuilt.lines()[i].position, 0) &&
            incremental.lines()[i].color == rebuilt.lines()[i].color;
  }
  CHECK(lines);
  REQUIRE(incremental.points().size() == rebuilt.points().size());
  bool points = true;
  for (std::size_t i = 0; i < rebuilt.points().size(); ++i) {
    points = points && near(incremental.points()[i].position, rebuilt.points()[i].position, 0) &&
             incremental.points()[i].color == rebuilt.points()[i].color;
  }
  CHECK(points);
}

}  // namespace

TEST_CASE("geometry cache: incremental updates equal a rebuild after random seeks", "[viewer]") {
  const std::uint64_t seed = GENERATE(1u, 2u);
  const bool polygons = GENERATE(false, true);
  INFO("seed " << seed << (polygons ? " uv_sphere (quads)" : " icosphere"));
  Session s{polygons ? uv_sphere(10, 6) : icosphere(2)};
  const Algorithm& a = algorithm_named("random_local_operations");
  RunRequest r{&a, a.parameters, &reference_track(), false};
  set_parameter(r.parameters, "count", "300");
  set_parameter(r.parameters, "seed", std::to_string(seed));
  s.start_run(r);
  REQUIRE(s.run()->wait(30));
  ColorSource colors{ColorMap::Valence, {}, 0, 1};
  GeometryCache cache;
  cache.rebuild(s.mesh(), colors);
  s.take_changes();
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 40; ++i) {
    const bool jump = i % 5 == 0;
    const long delta = jump ? long(rng() % 60) - 30 : (rng() % 2 ? 1 : -1);
    s.step(delta);
    const Changes changes = s.take_changes();
    REQUIRE_FALSE(changes.rebuild);
    cache.update(s.mesh(), changes.touched, colors);
  }
  s.seek(s.steps());
  cache.update(s.mesh(), s.take_changes().touched, colors);
  GeometryCache rebuilt;
  rebuilt.rebuild(s.mesh(), colors);
  check_equal(cache, rebuilt, s.mesh());
}

TEST_CASE("geometry cache: one step dirties a small neighbourhood", "[viewer]") {
  Session s{icosphere(3)};  // 1280 faces
  const Algorithm& a = algorithm_named("random_local_operations");
  s.start_run({&a, a.parameters, &reference_track(), false});
  REQUIRE(s.run()->wait(30));
  GeometryCache cache;
  cache.rebuild(s.mesh(), {});
  CHECK(cache.take_dirty().all);
  s.seek(10);  // in the middle of the first iteration: operations
  cache.update(s.mesh(), s.take_changes().touched, {});
  cache.take_dirty();
  s.step(1);
  cache.update(s.mesh(), s.take_changes().touched, {});
  const DirtyRanges dirty = cache.take_dirty();
  CHECK_FALSE(dirty.all);
  std::size_t written = 0;
  for (const Range& r : dirty.surface) written += r.end - r.begin;
  CHECK(written > 0);
  CHECK(written < cache.surface().size() / 20);
}

TEST_CASE("highlights: drawn for live elements, skipped for erased ones", "[viewer]") {
  Mesh mesh = icosphere(1);
  Highlights h;
  add_highlight(mesh, {ElementKind::Face, 0}, colors::kFocus, h);
  add_highlight(mesh, {ElementKind::Edge, 0}, colors::kFocus, h);
  add_highlight(mesh, {ElementKind::Halfedge, 1}, colors::kFocus, h);
  add_highlight(mesh, {ElementKind::Vertex, 2}, colors::kFocus, h);
  CHECK(h.triangles.size() == 3);
  CHECK(h.lines.size() == 2 + 4);
  CHECK(h.points.size() == 1);
  mesh.erase(mesh.face(1));
  Highlights none;
  add_highlight(mesh, {ElementKind::Face, 1}, colors::kFocus, none);
  add_highlight(mesh, {ElementKind::Vertex, 9999}, colors::kFocus, none);
  CHECK(none.triangles.empty());
  CHECK(none.points.empty());
}
