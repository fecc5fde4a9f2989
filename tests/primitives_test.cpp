// Protects the generated meshes: every primitive is valid, has the documented counts and
// topology, faces outward and sits where its contract says; jitter is reproducible and keeps
// meshes valid; make_primitive and the catalog accept exactly the documented parameters.
#include "mesh/primitives.h"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include "fixtures.h"
#include "mesh/geometry.h"
#include "mesh/quality.h"
#include "mesh/validate.h"

using namespace dgp;
using namespace dgp::test;

namespace {

struct Expected {
  std::string name;
  std::function<Mesh()> make;
  std::size_t vertices, edges, faces;
  long euler, genus;
  std::size_t boundary_loops;
  bool triangles;
};

// Counts from the closed forms in primitives.h / primitives.cpp, for several parameters.
std::vector<Expected> expected_primitives() {
  std::vector<Expected> list = {
      {"tetrahedron", [] { return tetrahedron(); }, 4, 6, 4, 2, 0, 0, true},
      {"cube", [] { return cube(); }, 8, 12, 6, 2, 0, 0, false},
      {"icosphere(0)", [] { return icosphere(0); }, 12, 30, 20, 2, 0, 0, true},
      {"icosphere(1)", [] { return icosphere(1); }, 42, 120, 80, 2, 0, 0, true},
      {"icosphere(3)", [] { return icosphere(3); }, 642, 1920, 1280, 2, 0, 0, true},
      {"grid(1, 1, quads)", [] { return grid(1, 1, false); }, 4, 4, 1, 1, 0, 1, false},
      {"disk(1, 3)", [] { return disk(1, 3); }, 4, 6, 3, 1, 0, 1, true},
  };
  for (auto [s, t] : {std::pair{3, 2}, {8, 4}, {5, 7}})
    list.push_back({"uv_sphere(" + std::to_string(s) + ", " + std::to_string(t) + ")",
                    [s, t] { return uv_sphere(s, t); }, std::size_t(2 + s * (t - 1)),
                    std::size_t(s * (2 * t - 1)), std::size_t(s * t), 2, 0, 0, t == 2});
  for (auto [n, m] : {std::pair{3, 3}, {24, 12}, {7, 4}})
    list.push_back({"torus(" + std::to_string(n) + ", " + std::to_string(m) + ")",
                    [n, m] { return torus(n, m); }, std::size_t(n * m), std::size_t(2 * n * m),
                    std::size_t(n * m), 0, 1, 0, false});
  for (bool tri : {true, false})
    for (auto [nx, ny] : {std::pair{1, 1}, {3, 2}, {10, 10}})
      list.push_back({"grid(" + std::to_string(nx) + ", " + std::to_string(ny) + ", " +
                          (tri ? "triangles)" : "quads)"),
                      [nx, ny, tri] { return grid(nx, ny, tri); }, std::size_t((nx + 1) * (ny + 1)),
                      std::size_t(nx * (ny + 1) + ny * (nx + 1) + (tri ? nx * ny : 0)),
                      std::size_t(nx * ny * (tri ? 2 : 1)), 1, 0, 1, tri});
  for (auto [n, s] : {std::pair{1, 6}, {4, 6}, {3, 5}}) {
    const std::size_t v = 1 + s * n * (n + 1) / 2, f = s * n * n;
    list.push_back({"disk(" + std::to_string(n) + ", " + std::to_string(s) + ")",
                    [n, s] { return disk(n, s); }, v, v + f - 1, f, 1, 0, 1, true});
  }
  for (bool tri : {false, true})
    for (auto [s, t] : {std::pair{3, 1}, {16, 4}})
      list.push_back({"cylinder(" + std::to_string(s) + ", " + std::to_string(t) + ", " +
                          (tri ? "triangles)" : "quads)"),
                      [s, t, tri] { return cylinder(s, t, tri); }, std::size_t(s * (t + 1)),
                      std::size_t(s * (t + 1) + s * t * (tri ? 2 : 1)),
                      std::size_t(s * t * (tri ? 2 : 1)), 0, 0, 2, tri});
  for (auto [s, t] : {std::pair{3, 1}, {8, 4}, {6, 9}})
    list.push_back({"schwarz_lantern(" + std::to_string(s) + ", " + std::to_string(t) + ")",
                    [s, t] { return schwarz_lantern(s, t); }, std::size_t(s * (t + 1)),
                    std::size_t(s * (t + 1) + 2 * s * t), std::size_t(2 * s * t), 0, 0, 2, true});
  return list;
}

// The few raw-record invariants a primitive must satisfy, checked without the validator so
// a failure here points at the primitive and not at validate().
void check_raw_records(const Mesh& mesh) {
  for (Index h = 0; h < mesh.halfedge_slots(); ++h) {
    const HalfedgeRecord& r = mesh.halfedge_record(h);
    REQUIRE(r.next < mesh.halfedge_slots());
    CHECK(mesh.halfedge_record(r.next).prev == h);
    CHECK(mesh.halfedge_record(r.next).vertex == mesh.halfedge_record(h ^ 1).vertex);
    CHECK(mesh.halfedge_record(r.next).face == r.face);
  }
  for (Index v = 0; v < mesh.vertex_slots(); ++v) {
    REQUIRE(mesh.vertex_halfedge(v) < mesh.halfedge_slots());  // primitives have no isolated vertex
    CHECK(mesh.halfedge_record(mesh.vertex_halfedge(v)).vertex == v);
  }
  for (Index f = 0; f < mesh.face_slots(); ++f)
    CHECK(mesh.halfedge_record(mesh.face_halfedge(f)).face == f);
}

// Enclosed volume by the divergence theorem (positive when faces point outward).
double signed_volume(const Mesh& mesh) {
  double volume = 0.0;
  for (Face f : mesh.faces())
    volume += glm::dot(face_centroid(f), face_normal(f)) * face_area(f) / 3.0;
  return volume;
}

bool same_positions(const Mesh& a, const Mesh& b) { return a.positions() == b.positions(); }

}  // namespace

TEST_CASE("every primitive is valid with the expected counts and topology", "[primitives]") {
  for (const Expected& e : expected_primitives()) {
    INFO(e.name);
    const Mesh mesh = e.make();
    check_raw_records(mesh);
    const ValidationReport report = validate(mesh);
    INFO(report.summary());
    REQUIRE(report.ok());

    CHECK(mesh.n_vertices() == e.vertices);
    CHECK(mesh.n_edges() == e.edges);
    CHECK(mesh.n_faces() == e.faces);
    const Topology t = topology(mesh);
    CHECK(t.euler_characteristic == e.euler);
    CHECK(t.genus == e.genus);
    CHECK(t.boundary_loops == e.boundary_loops);
    CHECK(t.components == 1);
    CHECK(t.triangle_mesh == e.triangles);
  }
}

TEST_CASE("primitives face outward", "[primitives][orientation]") {
  SECTION("closed meshes enclose a positive volume") {
    CHECK(signed_volume(tetrahedron()) == Approx(8 * std::sqrt(3.0) / 27).epsilon(1e-12));
    CHECK(signed_volume(cube()) == Approx(1.0).epsilon(1e-12));
    // Inscribed in the unit sphere: a little under 4 pi / 3.
    for (const Mesh& m : {icosphere(2), uv_sphere(16, 8)}) {
      CHECK(signed_volume(m) > 0.9 * 4 * std::numbers::pi / 3);
      CHECK(signed_volume(m) < 4 * std::numbers::pi / 3);
    }
    CHECK(signed_volume(torus(48, 24)) ==
          Approx(2 * std::numbers::pi * std::numbers::pi * 0.35 * 0.35).epsilon(0.02));
  }
  SECTION("planar meshes face +z") {
    for (const Mesh& m : {grid(3, 2), grid(3, 2, false), disk(3, 6), disk(2, 4)})
      for (Face f : m.faces()) CHECK(glm::distance(face_normal(f), glm::dvec3(0, 0, 1)) < 1e-12);
  }
  SECTION("open cylinders face away from their axis") {
    for (const Mesh& m : {cylinder(7, 3), cylinder(7, 3, true), schwarz_lantern(7, 3)}) {
      for (Face f : m.faces()) {
        const glm::dvec3 c = face_centroid(f), radial = glm::normalize(glm::dvec3(c.x, c.y, 0));
        CHECK(glm::dot(face_normal(f), radial) > 0.5);
      }
    }
  }
}

TEST_CASE("primitive vertices lie on their surfaces", "[primitives][geometry]") {
  constexpr double kTol = 1e-12;
  SECTION("spheres have unit radius") {
    for (const Mesh& m : {tetrahedron(), icosphere(0), icosphere(3), uv_sphere(9, 5)})
      for (Vertex v : m.vertices()) CHECK(std::abs(glm::length(v.position()) - 1.0) < kTol);
  }
  SECTION("the torus has its radii") {
    const double R = 2.0, r = 0.5;
    const Mesh t = torus(10, 6, R, r);
    for (Vertex v : t.vertices()) {
      const glm::dvec3 p = v.position();
      CHECK(std::abs(std::pow(std::hypot(p.x, p.y) - R, 2) + p.z * p.z - r * r) < kTol);
    }
  }
  SECTION("the grid spans the unit square, the disk the unit disk") {
    const BoundingBox box = bounding_box(grid(4, 3));
    CHECK(glm::distance(box.min, glm::dvec3(0, 0, 0)) == 0.0);
    CHECK(glm::distance(box.max, glm::dvec3(1, 1, 0)) == 0.0);
    const Mesh d = disk(3, 5);
    for (Vertex v : d.vertices()) {
      CHECK(glm::length(v.position()) < 1.0 + kTol);
      if (v.is_boundary()) CHECK(std::abs(glm::length(v.position()) - 1.0) < kTol);
    }
  }
  SECTION("cylinder and lantern vertices lie on the unit cylinder of height 1") {
    for (const Mesh& m : {cylinder(5, 3), schwarz_lantern(5, 3)}) {
      for (Vertex v : m.vertices()) {
        CHECK(std::abs(std::hypot(v.position().x, v.position().y) - 1.0) < kTol);
        CHECK(std::abs(v.position().z) <= 0.5);
      }
      CHECK(bounding_box(m).max.z - bounding_box(m).min.z == Approx(1.0).epsilon(kTol));
    }
  }
}

TEST_CASE("regular primitives have the regular valences", "[primitives][valence]") {
  SECTION("icosphere: 12 vertices of valence 5, the rest 6") {
    const QualityStats q = quality(icosphere(2));
    CHECK(q.valence_histogram == std::map<int, std::size_t>{{5, 12}, {6, 150}});
  }
  SECTION("torus: every vertex has valence 4") {
    CHECK(quality(torus(9, 5)).valence_histogram == std::map<int, std::size_t>{{4, 45}});
  }
  SECTION("disk with 6 sectors and triangle grid: 6 inside, 4 along the boundary sides") {
    for (const Mesh& m : {disk(4, 6), grid(5, 4)}) {
      for (Vertex v : m.vertices()) {
        if (!v.is_boundary()) CHECK(v.degree() == 6);
      }
    }
    const Mesh hexagonal = disk(4, 6);
    for (Vertex v : hexagonal.vertices())
      if (v.is_boundary()) CHECK((v.degree() == 4 || v.degree() == 3));
  }
}

TEST_CASE("jitter is deterministic and keeps meshes valid", "[primitives][jitter]") {
  const Mesh original = icosphere(2);
  SECTION("same seed, same positions; different seed, different positions") {
    for (std::uint64_t seed : {0ull, 1ull, 42ull, 0xdeadbeefull}) {
      INFO("seed " << seed);
      Mesh a = original, b = original, c = original;
      jitter(a, 0.3, seed);
      jitter(b, 0.3, seed);
      jitter(c, 0.3, seed + 1);
      CHECK(same_positions(a, b));
      CHECK_FALSE(same_positions(a, c));
      CHECK_FALSE(same_positions(a, original));
    }
  }
  SECTION("the offsets are pinned, so every standard library gives the same mesh") {
    // grid(1, 1) has exact coordinates, so these digits depend only on mt19937_64 and IEEE
    // arithmetic; they change only if the jitter algorithm changes.
    Mesh m = grid(1, 1);
    jitter(m, 0.25, 2024);
    const glm::dvec3 expected[] = {
        {0.056342272631762502, 0.14735803316348289, -0.11717142983173479},
        {1.0171152239017665, 0.033547448401820612, 0.051330400603563309},
        {-0.021155346589088631, 0.88152346471197029, 0.18539290818067772},
        {0.80185411342808621, 0.98401711383839174, 0.072256328288132776}};
    for (Index v = 0; v < 4; ++v) CHECK(glm::distance(m.vertex(v).position(), expected[v]) < 1e-15);
  }
  SECTION("each vertex moves at most fraction times its shortest edge; the mesh stays sound") {
    for (NamedMesh& named : all_meshes()) {
      for (std::uint64_t seed : {3ull, 11ull}) {
        INFO(named.name << ", seed " << seed);
        Mesh m = named.mesh;
        const double fraction = 0.3;
        jitter(m, fraction, seed);
        REQUIRE(validate(m).ok());
        for (Vertex v : m.vertices()) {
          double shortest = 1e300;
          for (Halfedge h : named.mesh.vertex(v.index()).outgoing())
            shortest = std::min(shortest, edge_length(h.edge()));
          CHECK(glm::distance(v.position(), named.mesh.vertex(v.index()).position()) <=
                fraction * shortest * (1 + 1e-12));
        }
        for (Edge e : m.edges())
          CHECK(edge_length(e) > 0.3 * edge_length(named.mesh.edge(e.index())));
        for (Face f : m.faces()) CHECK(face_area(f) > 0.0);
      }
    }
  }
  SECTION("fraction 0 leaves positions alone; a bad fraction throws") {
    Mesh m = original;
    jitter(m, 0.0, 5);
    CHECK(same_positions(m, original));
    CHECK_THROWS_AS(jitter(m, -0.1, 5), InvalidInput);
    CHECK_THROWS_AS(jitter(m, std::nan(""), 5), InvalidInput);
    CHECK_THROWS_AS(jitter(m, 1.5, 5), InvalidInput);
    CHECK(same_positions(m, original));
  }
}

TEST_CASE("the catalog lists every primitive with its documented defaults",
          "[primitives][catalog]") {
  const auto& catalog = primitive_catalog();
  std::set<std::string> names;
  for (const PrimitiveInfo& info : catalog) {
    INFO(info.name);
    CHECK(names.insert(info.name).second);
    CHECK_FALSE(info.description.empty());
    CHECK(info.description.find('\n') == std::string::npos);
    const Mesh m = make_primitive(info.name);  // the defaults build a valid mesh
    CHECK(validate(m).ok());
    CHECK(m.n_faces() > 0);
  }
  CHECK(names == std::set<std::string>{"tetrahedron", "cube", "icosphere", "uv_sphere", "torus",
                                       "grid", "disk", "cylinder", "schwarz_lantern"});
  auto defaults = [&](const std::string& name) {
    for (const PrimitiveInfo& info : catalog)
      if (info.name == name) return info.defaults;
    FAIL("no catalog entry " << name);
    return std::map<std::string, double>{};
  };
  using Params = std::map<std::string, double>;
  CHECK(defaults("icosphere") == Params{{"levels", 2}});
  CHECK(defaults("torus") == Params{{"major", 24}, {"minor", 12}, {"R", 1}, {"r", 0.35}});
  CHECK(defaults("grid") == Params{{"nx", 10}, {"ny", 10}, {"quads", 0}});
  CHECK(defaults("tetrahedron").empty());
}

TEST_CASE("make_primitive builds the same mesh as the direct call", "[primitives][catalog]") {
  CHECK(same_positions(make_primitive("icosphere"), icosphere(2)));
  CHECK(same_positions(make_primitive("icosphere", {{"levels", 1}}), icosphere(1)));
  CHECK(same_positions(make_primitive("torus", {{"R", 2}, {"minor", 5}}), torus(24, 5, 2.0)));
  const Mesh quads = make_primitive("grid", {{"nx", 2}, {"ny", 3}, {"quads", 1}});
  CHECK(same_positions(quads, grid(2, 3, false)));
  CHECK(quads.n_faces() == 6);
  CHECK(make_primitive("cylinder", {{"triangles", 1}, {"slices", 5}}).n_faces() ==
        cylinder(5, 4, true).n_faces());
  CHECK(make_primitive("schwarz_lantern", {{"slices", 5}, {"stacks", 2}}).n_faces() == 20);
}

TEST_CASE("make_primitive rejects bad names and parameters", "[primitives][catalog][errors]") {
  auto message = [](const std::string& name, const std::map<std::string, double>& params) {
    try {
      make_primitive(name, params);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  using Catch::Matchers::Contains;
  using Catch::Matchers::StartsWith;
  CHECK_THAT(message("foo", {}), StartsWith("make_primitive: unknown primitive 'foo' (known: "));
  CHECK_THAT(message("foo", {}), Contains("icosphere") && Contains("schwarz_lantern"));
  CHECK_THAT(message("icosphere", {{"lvls", 2}}),
             Contains("unknown parameter 'lvls'") && Contains("known: levels"));
  CHECK_THAT(message("cube", {{"size", 2}}), Contains("takes no parameters"));
  CHECK_THAT(message("icosphere", {{"levels", 9}}), Contains("between 0 and 8"));
  CHECK_THAT(message("icosphere", {{"levels", 2.5}}), Contains("whole number"));
  CHECK_THAT(message("icosphere", {{"levels", -1}}), Contains("between 0 and 8"));
  CHECK_THAT(message("icosphere", {{"levels", std::nan("")}}), Contains("finite"));
  CHECK_THAT(message("grid", {{"nx", 1e30}}), Contains("between"));  // no int overflow
  CHECK_THAT(message("grid", {{"nx", 0}}), Contains("between 1 and"));
  CHECK_THAT(message("grid", {{"quads", 2}}), Contains("0 or 1"));
  CHECK_THAT(message("torus", {{"r", -0.1}}), Contains("positive"));
  CHECK_THAT(message("torus", {{"r", 1.5}}), StartsWith("torus: radii"));
  CHECK_THAT(message("torus", {{"R", 1e300}}), Contains("at most"));
  CHECK_THAT(message("grid", {{"nx", 100000}, {"ny", 100000}}),
             Contains("limit") || Contains("more than"));
  CHECK_THAT(message("disk", {{"rings", 1000000}}), Contains("more than"));
}

TEST_CASE("direct primitive calls reject out-of-range arguments", "[primitives][errors]") {
  CHECK_THROWS_AS(icosphere(-1), InvalidInput);
  CHECK_THROWS_AS(icosphere(9), InvalidInput);
  CHECK_THROWS_AS(uv_sphere(2, 4), InvalidInput);
  CHECK_THROWS_AS(uv_sphere(4, 1), InvalidInput);
  CHECK_THROWS_AS(torus(2, 4), InvalidInput);
  CHECK_THROWS_AS(torus(4, 4, 1.0, 0.0), InvalidInput);
  CHECK_THROWS_AS(torus(4, 4, std::numeric_limits<double>::infinity(), 0.5), InvalidInput);
  CHECK_THROWS_AS(grid(0, 3), InvalidInput);
  CHECK_THROWS_AS(grid(-5, 3), InvalidInput);
  CHECK_THROWS_AS(grid(1 << 30, 1 << 30), InvalidInput);
  CHECK_THROWS_AS(disk(0, 6), InvalidInput);
  CHECK_THROWS_AS(disk(3, 2), InvalidInput);
  CHECK_THROWS_AS(cylinder(2, 1), InvalidInput);
  CHECK_THROWS_AS(cylinder(3, 0), InvalidInput);
  CHECK_THROWS_AS(schwarz_lantern(3, 0), InvalidInput);
  CHECK_THROWS_AS(schwarz_lantern(1 << 30, 1 << 30), InvalidInput);
}
