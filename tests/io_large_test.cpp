// Protects the readers' fast paths: a million-face mesh round-trips exactly through every
// format (positions bit for bit, so text keeps all 17 significant digits), and on the
// files the fast paths accept they give the very soup the exact readers give.

#include <cmath>

#include "io_test_util.h"
#include "mesh/io_detail.h"

using namespace dgp;
using io_test::TempDir;

namespace {

// An n x n grid of quads split into triangles, with seeded random doubles of every
// magnitude as positions (about a million faces for n = 708).
PolygonSoup random_grid(int n, std::uint64_t seed) {
  PolygonSoup soup;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const auto side = static_cast<Index>(n + 1);
  soup.positions.resize(std::size_t(side) * side);
  for (glm::dvec3& p : soup.positions)
    for (int axis = 0; axis < 3; ++axis) p[axis] = std::ldexp(mantissa(rng), exponent(rng));
  soup.corners.reserve(6 * std::size_t(n) * n);
  soup.face_begin.reserve(2 * std::size_t(n) * n + 1);
  for (Index y = 0; y < Index(n); ++y) {
    for (Index x = 0; x < Index(n); ++x) {
      const Index a = y * side + x, b = a + 1, c = a + side, d = c + 1;
      soup.add_face({a, b, d});
      soup.add_face({a, d, c});
    }
  }
  return soup;
}

bool same_bits(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::dvec3)) == 0;
}

void check_same(const PolygonSoup& back, const PolygonSoup& soup) {
  CHECK(back.face_begin == soup.face_begin);
  CHECK(back.corners == soup.corners);
  CHECK(same_bits(back.positions, soup.positions));
}

// Write, read back, build, write the mesh, read back: every step exact. One test case per
// format, so each runs in its own process.
void check_round_trip(const char* name, MeshFormat format) {
  const std::uint64_t seed = 20261222;
  INFO("seed " << seed);
  TempDir dir;
  const PolygonSoup soup = random_grid(708, seed);
  REQUIRE(soup.n_faces() == 1002528);
  const std::string path = dir.file(name);
  write_soup(soup, path, format);
  check_same(read_soup(path), soup);
  const BuildResult built = read_mesh(path);
  CHECK(built.mesh.n_faces() == soup.n_faces());
  check_same(to_soup(built.mesh), soup);
  write_mesh(built.mesh, path, format);
  check_same(read_soup(path), soup);
}

}  // namespace

TEST_CASE("a million-face mesh round-trips exactly: OBJ", "[io][roundtrip][large]") {
  check_round_trip("grid.obj", MeshFormat::Obj);
}
TEST_CASE("a million-face mesh round-trips exactly: OFF", "[io][roundtrip][large]") {
  check_round_trip("grid.off", MeshFormat::Off);
}
TEST_CASE("a million-face mesh round-trips exactly: ASCII PLY", "[io][roundtrip][large]") {
  check_round_trip("ascii.ply", MeshFormat::PlyAscii);
}
TEST_CASE("a million-face mesh round-trips exactly: binary PLY", "[io][roundtrip][large]") {
  check_round_trip("binary.ply", MeshFormat::PlyBinary);
}

TEST_CASE("the fast paths read what the exact readers read", "[io][fast]") {
  struct Case {
    const char* name;
    std::string text;
  };
  const Case obj_cases[] = {
      {"plain", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"relative, weights, CRLF, no final newline",
       "v 0 0 0 1\r\nv 1 0 0\r\n\r\nv 0 1 0 1 0.5 0.5\r\nf -3 -2 -1\r\nf 3 2 1"},
      {"comments, groups, texture lines",
       "# c\nmtllib a.mtl\no x\ng y\nusemtl m\ns off\n"
       "v 1e-300 -0.0 5e-324\nv 1 0 0\nv 0 1 0\nvt 0 1\n"
       "vn 0 0 1\n  f\t1 2 3  \n"},
      {"forward reference", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"},
  };
  const Case off_cases[] = {
      {"plain", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"colours, blank lines, CRLF",
       "COFF\r\n3 1 0\r\n\r\n0 0 0 1 0 0\r\n1 0 0 0 1 0\r\n"
       "0 1 0 0 0 1\r\n3 0 1 2 0.5 0.5 0.5\r\n\r\n"},
      {"no final newline, tabs", "OFF 3 1 0\n0\t0 0\n1 0 0\n0 1 0\n3\t0 1 2"},
  };
  for (const Case& c : obj_cases) {
    SECTION(std::string("obj: ") + c.name) {
      PolygonSoup fast;
      REQUIRE(detail::fast_read_obj(c.text, fast));
      check_same(fast, detail::read_obj(c.text, "test.obj", true).soup);
    }
  }
  for (const Case& c : off_cases) {
    SECTION(std::string("off: ") + c.name) {
      const PolygonSoup exact = detail::read_off(c.text, "test.off", true).soup;
      check_same(detail::read_off(c.text, "test.off").soup, exact);
    }
  }
  SECTION("binary ply with float coordinates and an extra element") {
    io_test::Bytes b(
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property uchar red\nproperty float y\nproperty float z\nelement face 1\n"
        "property uchar flags\nproperty list uchar int vertex_indices\nproperty short s\n"
        "element edge 2\nproperty int a\nproperty int b\nend_header\n");
    for (int v = 0; v < 3; ++v) b.put(float(v) / 3).put<std::uint8_t>(7).put(0.1f).put(-0.0f);
    b.put<std::uint8_t>(1).put<std::uint8_t>(3).put(0).put(1).put(2).put<std::int16_t>(-1);
    for (int i = 0; i < 4; ++i) b.put(i);
    const std::string data = b.str();
    const detail::PlyHeader header = detail::parse_ply_header(data, "test.ply");
    PolygonSoup fast;
    REQUIRE(detail::fast_read_ply_binary(header, data, fast));
    check_same(fast, detail::read_ply(data, "test.ply", true).soup);
  }
}

TEST_CASE("the fast paths give up on what they do not expect", "[io][fast]") {
  // Each of these is either an error or a form only the exact reader knows; the fast path
  // must leave it to the exact reader and keep nothing.
  const char* obj_texts[] = {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/2 3/3\n",
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n",
                             "v 0 0 nan\n",
                             "v +1 0 0\n",
                             "v 1 0 0 # comment\n",
                             "v 0 0 0\nv 1 0 0\nf 1 2\n",
                             "# \x01\n"};
  for (const char* text : obj_texts) {
    INFO(text);
    PolygonSoup soup;
    CHECK_FALSE(detail::fast_read_obj(text, soup));
    CHECK(soup == PolygonSoup{});
  }
  const char* off_bodies[] = {
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",          "0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
      "0 0 0\n1 0 0 # c\n0 1 0\n3 0 1 2\n",      "0 0 0\n1 0 0\n0 1\n3 0 1 2\n",
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "0 0 0\n1 0 1e999\n"};
  for (const char* body : off_bodies) {
    INFO(body);
    PolygonSoup soup;
    CHECK_FALSE(detail::fast_read_off_body(body, 3, 1, soup));
    CHECK(soup == PolygonSoup{});
  }
}
