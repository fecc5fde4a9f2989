// Protects write_mesh, which writes the mesh in place (no soup copy): its files are byte for
// byte those of write_soup(to_soup(mesh)) in every format, for meshes with erased elements,
// polygons (a 300-gon needs PLY's wide counts) and boundaries; a mesh it cannot write is
// refused before any file is created.

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "fixtures.h"
#include "io_test_util.h"
#include "mesh/errors.h"

using namespace dgp;
using io_test::TempDir;

namespace {

struct Format {
  const char* name;
  MeshFormat format;
};
constexpr Format kFormats[] = {{"m.obj", MeshFormat::Obj},
                               {"m.off", MeshFormat::Off},
                               {"ascii.ply", MeshFormat::PlyAscii},
                               {"binary.ply", MeshFormat::PlyBinary}};

void check_same_bytes_as_soup_path(const Mesh& mesh) {
  TempDir dir;
  for (const Format& f : kFormats) {
    INFO(f.name);
    const std::string direct = dir.file(std::string("direct_") + f.name);
    const std::string via_soup = dir.file(std::string("soup_") + f.name);
    write_mesh(mesh, direct, f.format);
    write_soup(to_soup(mesh), via_soup, f.format);
    const std::string bytes = io_test::read_bytes(direct);
    CHECK(bytes.size() > 0);
    CHECK(bytes == io_test::read_bytes(via_soup));
  }
}

// Erases the faces with their edges and vertices (a whole component), as an operation leaves
// them before garbage collection.
void erase_component(Mesh& mesh, const std::vector<Index>& faces) {
  std::set<Index> edges, vertices;
  for (Index f : faces) {
    for (Halfedge h : mesh.face(f).halfedges()) {
      edges.insert(h.edge().index());
      vertices.insert(h.vertex().index());
    }
  }
  for (Index f : faces) mesh.erase(mesh.face(f));
  for (Index e : edges) mesh.erase(mesh.edge(e));
  for (Index v : vertices) mesh.erase(mesh.vertex(v));
}

PolygonSoup shifted(PolygonSoup soup, const PolygonSoup& before) {
  const auto shift = static_cast<Index>(before.positions.size());
  for (Index& v : soup.corners) v += shift;
  PolygonSoup all = before;
  all.positions.insert(all.positions.end(), soup.positions.begin(), soup.positions.end());
  for (std::size_t f = 0; f < soup.n_faces(); ++f) all.add_face(soup.face(f));
  return all;
}

Mesh polygon(Index n) {
  PolygonSoup soup;
  std::vector<Index> face;
  for (Index i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    soup.positions.push_back({std::cos(a), std::sin(a), 0.1 * i});
    face.push_back(i);
  }
  soup.add_face(face);
  return mesh_from_soup(soup);
}

}  // namespace

TEST_CASE("write_mesh writes the bytes of write_soup(to_soup(mesh))", "[io][write]") {
  SECTION("closed, boundary and polygon meshes") {
    for (const test::NamedMesh& m : test::all_meshes()) {
      INFO(m.name);
      check_same_bytes_as_soup_path(m.mesh);
    }
  }
  SECTION("a 300-gon (PLY face counts wider than a byte)") {
    check_same_bytes_as_soup_path(polygon(300));
  }
  SECTION("an erased component between two live ones: vertices renumbered") {
    // Parts in order: a quad grid, an icosphere, a triangle grid; the icosphere is erased.
    const PolygonSoup first = to_soup(grid(3, 2, false));
    const PolygonSoup middle = shifted(to_soup(icosphere(1)), first);
    const PolygonSoup all = shifted(to_soup(grid(4, 3)), middle);
    Mesh mesh = mesh_from_soup(all);
    std::vector<Index> erased;
    for (auto f = Index(first.n_faces()); f < Index(middle.n_faces()); ++f) erased.push_back(f);
    erase_component(mesh, erased);
    REQUIRE(mesh.n_vertices() < mesh.vertex_slots());
    check_same_bytes_as_soup_path(mesh);
  }
  SECTION("seeded random faces erased, vertices kept") {
    const std::uint64_t seed = 20261222;
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    Mesh mesh = test::jittered(grid(12, 9), 0.3, seed);
    for (Index f = 0; f < mesh.face_slots(); ++f)
      if (rng() % 3 == 0) mesh.erase(mesh.face(f));
    REQUIRE(mesh.n_faces() < mesh.face_slots());
    check_same_bytes_as_soup_path(mesh);
  }
}

TEST_CASE("write_mesh refuses a mesh it cannot write before creating the file", "[io][write]") {
  TempDir dir;
  Mesh mesh = grid(3, 3);
  const std::string path = dir.file("refused.off");
  SECTION("a face cycle that never closes") {
    const Halfedge h = mesh.face(0).halfedge();
    h.next().next().set_next(h.next());
    CHECK_THROWS_AS(write_mesh(mesh, path), TopologyError);
  }
  SECTION("a corner on an erased vertex") {
    mesh.erase(mesh.face(0).halfedge().vertex());
    CHECK_THROWS_AS(write_mesh(mesh, path), TopologyError);
  }
  SECTION("a face of two corners") {
    const Halfedge h = mesh.face(0).halfedge();
    h.next().set_next(h);
    CHECK_THROWS_WITH(write_mesh(mesh, path),
                      "write_mesh: face 0 has 2 corners (at least 3 needed)");
  }
  SECTION("a non-finite position") {
    mesh.vertex(5).set_position({0, std::numeric_limits<double>::infinity(), 0});
    CHECK_THROWS_WITH(write_mesh(mesh, path),
                      Catch::Contains("write_mesh: vertex 5 has a non-finite"));
  }
  CHECK_FALSE(std::filesystem::exists(path));
}
