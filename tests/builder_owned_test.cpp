// Protects build_mesh(PolygonSoup&&), the path every file read takes: it must build the
// very mesh build_mesh(const PolygonSoup&) builds (same records, same vertex map), leave
// the soup empty when it builds and untouched when it throws, with the same messages.
// That path frees a triangle soup's face offsets before the analysis and gives the
// corners back page by page as it reads them, which only large soups reach.

#include "builder_soups.h"

using namespace dgp;
using namespace dgp::builder_test;

namespace {

void check_same_records(const Mesh& a, const Mesh& b) {
  REQUIRE(a.halfedge_slots() == b.halfedge_slots());
  REQUIRE(a.vertex_slots() == b.vertex_slots());
  REQUIRE(a.face_slots() == b.face_slots());
  for (Index h = 0; h < a.halfedge_slots(); ++h)
    CHECK(a.halfedge_record(h) == b.halfedge_record(h));
  for (Index v = 0; v < a.vertex_slots(); ++v) {
    CHECK(a.vertex_halfedge(v) == b.vertex_halfedge(v));
    CHECK(a.vertex_position(v) == b.vertex_position(v));
  }
  for (Index f = 0; f < a.face_slots(); ++f) CHECK(a.face_halfedge(f) == b.face_halfedge(f));
}

}  // namespace

TEST_CASE("build_mesh of a soup it may consume builds the same mesh", "[builder][owned]") {
  PolygonSoup with_isolated = grid(3, 2);
  with_isolated.positions.push_back({9.0, 9.0, 9.0});  // no face uses it
  const std::pair<const char*, PolygonSoup> soups[] = {
      {"triangles with a boundary", grid(4, 3, true)},
      {"quads", grid(4, 3)},
      {"closed", tetrahedron()},
      {"two components, mixed degrees", disjoint_union(grid(2, 2), tetrahedron())},
      {"an isolated vertex", with_isolated},
      {"large triangles, given back page by page", grid(400, 300, true)},
      {"large quads, given back page by page", grid(300, 300)}};
  for (const auto& [name, soup] : soups) {
    for (const IsolatedVertices mode : {IsolatedVertices::Keep, IsolatedVertices::Drop}) {
      SECTION(std::string(name) + (mode == IsolatedVertices::Keep ? ", keep" : ", drop")) {
        BuildOptions options;
        options.isolated = mode;
        const BuildResult copied = build_mesh(soup, options);
        PolygonSoup consumed = soup;
        const BuildResult moved = build_mesh(std::move(consumed), options);
        check_same_records(moved.mesh, copied.mesh);
        CHECK(moved.vertex_map == copied.vertex_map);
        CHECK(moved.dropped_isolated == copied.dropped_isolated);
        require_valid(moved.mesh,
                      mode == IsolatedVertices::Keep && name == std::string("an isolated vertex"));
        CHECK(consumed == PolygonSoup{});
      }
    }
  }
}

TEST_CASE("build_mesh of a soup it may consume leaves it untouched when it throws",
          "[builder][owned]") {
  const PolygonSoup bad = from_faces(4, {{0, 1, 2}, {0, 1, 3}, {0, 1, 2}});  // edge (0, 1) x3
  PolygonSoup consumed = bad;
  CHECK_THROWS_AS(build_mesh(std::move(consumed), {}), BuildError);
  CHECK(consumed == bad);
}

TEST_CASE("build_mesh of a soup it may consume reports what the copying build reports",
          "[builder][owned]") {
  // Triangles only, so the analysis runs without the face offsets: every face named in a
  // message must still be the right one.
  PolygonSoup bad = grid(6, 5, true);
  bad.add_face({0, 1, 2});     // edge (0, 1) a third time
  bad.add_face({8, 7, 15});    // against the orientation of its neighbours
  bad.add_face({40, 41, 40});  // repeated vertex
  bad.add_face({2, 99, 3});    // out of range
  bad.positions[20].x = std::numeric_limits<double>::infinity();
  BuildOptions options;
  options.max_problems = 100;
  std::vector<BuildProblem> copied, moved;
  try {
    build_mesh(bad, options);
  } catch (const BuildError& e) {
    copied = e.problems();
  }
  PolygonSoup consumed = bad;
  try {
    build_mesh(std::move(consumed), options);
  } catch (const BuildError& e) {
    moved = e.problems();
  }
  REQUIRE(copied.size() >= 5);
  REQUIRE(moved.size() == copied.size());
  for (std::size_t i = 0; i < copied.size(); ++i) {
    CAPTURE(copied[i].message);
    CHECK(moved[i].kind == copied[i].kind);
    CHECK(moved[i].face == copied[i].face);
    CHECK(moved[i].vertex == copied[i].vertex);
    CHECK(moved[i].message == copied[i].message);
  }
  CHECK(consumed == bad);
}
