// Ops::apply: every local operation of the list by its name runs exactly as its typed call
// does (same mesh after, same element returned, one journal step), and a wrong name or a
// target of the wrong kind is refused before anything changes.
#include <functional>

#include <catch2/catch.hpp>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "mesh/compare.h"
#include "mesh/primitives.h"

using namespace dgp;

namespace {

using Typed = std::function<std::optional<ElementRef>(Ops&, Index)>;

template <class Result>
std::optional<ElementRef> as_ref(const std::optional<Result>& result) {
  if (!result) return std::nullopt;
  return ElementRef{Result::kind, result->index()};
}

// The typed call of each local operation, written out here independently of the list.
Typed typed(std::string_view name) {
  if (name == "flip_edge") return [](Ops& o, Index i) { return as_ref(o.flip(o.mesh().edge(i))); };
  if (name == "split_edge")
    return [](Ops& o, Index i) { return as_ref(o.split(o.mesh().edge(i))); };
  if (name == "collapse_edge")
    return [](Ops& o, Index i) { return as_ref(o.collapse(o.mesh().edge(i))); };
  if (name == "triangulate_face")
    return [](Ops& o, Index i) { return as_ref(o.triangulate(o.mesh().face(i))); };
  if (name == "collapse_face")
    return [](Ops& o, Index i) { return as_ref(o.collapse_face(o.mesh().face(i))); };
  if (name == "dissolve_edge")
    return [](Ops& o, Index i) { return as_ref(o.dissolve(o.mesh().edge(i))); };
  if (name == "extrude_face")
    return [](Ops& o, Index i) { return as_ref(o.extrude(o.mesh().face(i))); };
  FAIL("no typed call for " << name);
  return {};
}

// Quads and triangles, closed: every operation has targets it takes and ones it refuses.
Mesh mixed_mesh() { return uv_sphere(8, 6); }

}  // namespace

TEST_CASE("apply runs each local operation as its typed call does", "[ops][functions]") {
  int operations = 0;
  for (const FunctionInfo& info : assignment_functions()) {
    if (info.kind != FunctionKind::LocalOperation) continue;
    ++operations;
    const ElementKind kind = info.element == "face" ? ElementKind::Face : ElementKind::Edge;
    int applied = 0;
    const Mesh start = mixed_mesh();
    const std::size_t targets = start.slots(kind);
    for (Index i = 0; i < targets; ++i) {
      INFO(info.name << " on " << element_name(kind, i));
      Mesh by_name = start, by_type = start;
      Journal journal(by_name);
      Ops named(by_name, {.track = &reference_track(), .journal = &journal, .checked = true});
      Ops direct(by_type, {.track = &reference_track(), .checked = true});
      const auto got = named.apply(info.name, {kind, i}, "test");
      const auto want = typed(info.name)(direct, i);
      REQUIRE(got == want);
      REQUIRE(identical_records(by_name, by_type));
      CHECK(journal.size() == (got ? 1u : 0u));
      if (got) {
        ++applied;
        // Named as the CLI names it: "collapse_face f3", not "collapse f3" (collapse_edge's).
        CHECK(journal.step(1)->label ==
              std::string(short_name(info)) + " " + element_name(kind, i) + " (test)");
      }
    }
    INFO(info.name);
    CHECK(applied > 0);
  }
  CHECK(operations == 7);
}

TEST_CASE("apply refuses a wrong name or target before changing anything", "[ops][functions]") {
  Mesh mesh = mixed_mesh();
  const Mesh before = mesh;
  Ops ops(mesh, {.track = &reference_track(), .checked = true});
  CHECK_THROWS_WITH(ops.apply("flip_edge", {ElementKind::Face, 0}),
                    "flip_edge takes an edge, not f0");
  CHECK_THROWS_WITH(ops.apply("extrude_face", {ElementKind::Edge, 3}),
                    "extrude_face takes a face, not e3");
  CHECK_THROWS_WITH(ops.apply("loop_subdivide", {ElementKind::Edge, 0}),
                    Catch::Contains("not a local operation"));
  CHECK_THROWS_AS(ops.apply("flip", {ElementKind::Edge, 0}), InvalidInput);
  CHECK(ops.operations() == 0);
  CHECK(identical_records(mesh, before));
}

TEST_CASE("apply on a stub passes its NotImplemented through", "[ops][functions]") {
  Mesh mesh = mixed_mesh();
  Ops ops(mesh, {.track = &student_track()});
  for (const FunctionInfo& info : assignment_functions()) {
    if (info.kind != FunctionKind::LocalOperation) continue;
    const ElementKind kind = info.element == "face" ? ElementKind::Face : ElementKind::Edge;
    CHECK_THROWS_WITH(ops.apply(info.name, {kind, 0}), Catch::Contains(std::string(info.section)));
  }
}

// A track whose operation hands back a handle Ops cannot trust: the grader reports it as
// "returned a null handle or a handle of another mesh", by the stop reason, not the text.
TEST_CASE("a null or foreign handle returned by an operation stops Ops", "[ops][bad-result]") {
  static Mesh other = icosphere(0);
  Track track = reference_track();
  track.name = "returns bad handles";
  track.flip_edge = [](Mesh&, Edge) -> std::optional<Edge> { return Edge(); };
  track.split_edge = [](Mesh&, Edge) -> std::optional<Vertex> { return other.vertex(0); };
  for (const bool checked : {false, true}) {
    INFO("checked " << checked);
    Mesh mesh = icosphere(0);
    Ops ops(mesh, {.track = &track, .checked = checked});
    for (const char* name : {"flip_edge", "split_edge"}) {
      INFO(name);
      try {
        ops.apply(name, {ElementKind::Edge, 0});
        FAIL("no stop");
      } catch (const OpsStopped& stopped) {
        CHECK(stopped.reason() == OpsStopped::Reason::BadResult);
        CHECK_THAT(stopped.what(),
                   Catch::Contains("returned a null handle or a handle of another mesh"));
      }
    }
  }
}
