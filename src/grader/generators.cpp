#include "grader/generators.h"

#include "mesh/builder.h"
#include "mesh/io.h"
#include "mesh/primitives.h"
#include "mesh/soup.h"

namespace dgp::grader {
namespace {

Mesh from_soup(std::vector<glm::dvec3> positions, std::initializer_list<std::vector<Index>> faces) {
  PolygonSoup soup;
  soup.positions = std::move(positions);
  for (const std::vector<Index>& face : faces) soup.add_face(std::span(face.data(), face.size()));
  return mesh_from_soup(soup);
}

}  // namespace

Mesh jittered(Mesh mesh, double fraction, std::uint64_t seed) {
  jitter(mesh, fraction, seed);
  return mesh;
}

Mesh scene(const std::string& name) {
  return canonical(read_mesh(std::string(DGP_SCENES_DIR) + "/" + name).mesh);
}

Mesh single_triangle() { return from_soup({{0, 0, 0}, {1, 0, 0}, {0.3, 0.9, 0}}, {{0, 1, 2}}); }

Mesh pillow() { return from_soup({{0, 0, 0}, {1, 0, 0}, {0.4, 0.8, 0.1}}, {{0, 1, 2}, {1, 0, 2}}); }

Mesh starred_icosahedron() {
  Mesh ico = icosphere(0);
  PolygonSoup soup = to_soup(ico);
  const std::vector<Index> split(soup.face(0).begin(), soup.face(0).end());
  const glm::dvec3 centre =
      (soup.positions[split[0]] + soup.positions[split[1]] + soup.positions[split[2]]) / 3.0;
  PolygonSoup starred;
  starred.positions = soup.positions;
  starred.positions.push_back(centre * 1.05);
  const Index d = Index(starred.positions.size() - 1);
  for (std::size_t f = 1; f < soup.n_faces(); ++f) starred.add_face(soup.face(f));
  for (int k = 0; k < 3; ++k) starred.add_face({split[k], split[(k + 1) % 3], d});
  return mesh_from_soup(starred);
}

Mesh quad_with_chord() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-0.2, 1.6, 0.3}},
                   {{0, 1, 2, 3}, {0, 3, 4}, {0, 4, 2}, {2, 4, 3}});
}

Mesh hexagon_fan() {
  std::vector<glm::dvec3> positions;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * 3.14159265358979 / 3;
    positions.push_back({std::cos(angle), std::sin(angle), 0.05 * k});
  }
  for (int k = 0; k < 6; ++k) {
    const double angle = (k + 0.5) * 3.14159265358979 / 3;
    positions.push_back({1.8 * std::cos(angle), 1.8 * std::sin(angle), 0});
  }
  PolygonSoup soup;
  soup.positions = positions;
  soup.add_face({0, 1, 2, 3, 4, 5});
  for (Index k = 0; k < 6; ++k) soup.add_face({(k + 1) % 6, k, Index(6 + k)});
  return mesh_from_soup(soup);
}

Mesh pentagon_and_ear() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1.3, 0.8, 0}, {0.5, 1.4, 0}, {-0.3, 0.8, 0.5}},
                   {{0, 1, 2, 3, 4}, {1, 0, 4}});
}

Mesh faces_sharing_a_corner() {
  // a b w r s p1 p2 p3 p4: the faces of ab, (a b r w s) and (b a p1 p2 w p3 p4), both hold w.
  return from_soup({{0, 0, 0},
                    {1, 0, 0},
                    {0.5, 1, 0},
                    {1, 0.6, 0.1},
                    {0, 0.6, 0.1},
                    {-0.5, -0.5, -0.3},
                    {-0.6, 1, -0.3},
                    {1.6, 1, -0.3},
                    {1.5, -0.5, -0.3}},
                   {{0, 1, 3, 2, 4}, {1, 0, 5, 6, 2, 7, 8}, {0, 4, 2, 6, 5}, {1, 8, 7, 2, 3}});
}

Mesh quad_grid_with_degree2_vertex() {
  PolygonSoup soup = to_soup(grid(3, 3, false));
  // The middle quad's first edge is interior; its midpoint joins both faces of that edge.
  const std::vector<Index> middle(soup.face(4).begin(), soup.face(4).end());
  const Index u = middle[0], v = middle[1];
  const Index m = Index(soup.positions.size());
  soup.positions.push_back(0.5 * (soup.positions[u] + soup.positions[v]));
  PolygonSoup cut;
  cut.positions = soup.positions;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    std::vector<Index> face;
    const auto corners = soup.face(f);
    for (std::size_t k = 0; k < corners.size(); ++k) {
      face.push_back(corners[k]);
      const Index next = corners[(k + 1) % corners.size()];
      if ((corners[k] == u && next == v) || (corners[k] == v && next == u)) face.push_back(m);
    }
    cut.add_face(std::span(face.data(), face.size()));
  }
  return mesh_from_soup(cut);
}

Mesh partly_triangulated_grid() {
  const PolygonSoup soup = to_soup(grid(4, 4, false));
  PolygonSoup cut;
  cut.positions = soup.positions;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    const std::vector<Index> q(soup.face(f).begin(), soup.face(f).end());
    if (f % 2 == 0 && q.size() == 4) {
      cut.add_face({q[0], q[1], q[2]});
      cut.add_face({q[0], q[2], q[3]});
    } else {
      cut.add_face(std::span(q.data(), q.size()));
    }
  }
  return mesh_from_soup(cut);
}

Mesh cut_quad_pillow() {
  return from_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}},
                   {{0, 1, 2, 3}, {0, 3, 2}, {0, 2, 1}});
}

Mesh octahedron() {
  return from_soup(
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

Mesh triangle_inside_pentagon() {
  // a b x c d r: T (a b x), P (a x b c d), Q (b a r), and two faces closing the rest.
  return from_soup(
      {{0, 0, 0}, {1, 0, 0}, {0.5, 0.4, 0.3}, {1.2, 1, 0}, {-0.2, 1, 0}, {0.5, -0.8, -0.5}},
      {{0, 1, 2}, {0, 2, 1, 3, 4}, {1, 0, 5}, {1, 5, 4, 3}, {5, 0, 4}});
}

Mesh hexagon_with_outer_chord() {
  std::vector<glm::dvec3> positions;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * 3.14159265358979 / 3;
    positions.push_back({std::cos(angle), std::sin(angle), 0.3 * (k % 2)});
  }
  return from_soup(positions, {{0, 1, 2, 3, 4, 5}, {0, 5, 4, 3}, {3, 2, 1, 0}});
}

Mesh canonical(const Mesh& mesh) { return mesh_from_soup(to_soup(mesh)); }

bool is_interior_edge(Edge e) { return !e.v0().is_boundary() && !e.v1().is_boundary(); }
bool touches_boundary(Edge e) { return !e.is_boundary() && !is_interior_edge(e); }
bool is_boundary_edge(Edge e) { return e.is_boundary(); }

}  // namespace dgp::grader
