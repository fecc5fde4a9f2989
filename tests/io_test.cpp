// Protects reading and writing mesh files: exact round trips in every format, and the
// readers' understanding of hand-written files as other programs write them. Bad input
// and fuzzing are in io_bad_input_test.cpp.

#include <cfloat>
#include <cmath>
#include <limits>

#include "io_test_util.h"
#include "mesh/validate.h"

using namespace dgp;
using io_test::Bytes;
using io_test::TempDir;

namespace {

// Doubles that a careless writer or reader gets wrong, plus seeded random bit patterns.
std::vector<glm::dvec3> awkward_positions(std::uint64_t seed) {
  const double hard[] = {0.1,
                         1.0 / 3.0,
                         -2.0 / 3.0,
                         0.30000000000000004,
                         1.2345678901234567,
                         -1.2345678901234567e-7,
                         std::numeric_limits<double>::denorm_min(),
                         DBL_MIN,
                         -DBL_MAX,
                         1e300,
                         -0.0,
                         123456789.12345679,
                         std::nextafter(1.0, 2.0),
                         M_PI,
                         9007199254740993.0,
                         2.2250738585072014e-308,
                         5e-324,
                         1e22};
  std::vector<glm::dvec3> positions;
  const std::size_t n_hard = std::size(hard);
  for (std::size_t i = 0; i < n_hard; i += 3) {
    positions.emplace_back(hard[i], hard[(i + 1) % n_hard], hard[(i + 2) % n_hard]);
  }
  std::mt19937_64 rng(seed);
  while (positions.size() < 40) {
    double xyz[3];
    for (double& c : xyz) {
      do {
        c = std::bit_cast<double>(rng());
      } while (!std::isfinite(c));
    }
    positions.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return positions;
}

bool same_bits(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::dvec3)) == 0;
}

}  // namespace

TEST_CASE("round trip soup -> file -> soup is exact in every format", "[io][roundtrip]") {
  const std::uint64_t seed = 20240611;
  INFO("seed " << seed);
  TempDir dir;
  PolygonSoup soup = io_test::mixed_soup(awkward_positions(seed));
  // More corners than a uchar holds: PLY needs a wider count, and tinyobjloader keeps
  // counts in a uchar, so the OBJ reader must not trust them.
  std::vector<Index> big_face;
  for (Index i = 0; i < 300; ++i) big_face.push_back(i % 40);
  soup.add_face(big_face);

  struct Case {
    const char* name;
    MeshFormat format;
    const char* header;  // how the file must start
  };
  const Case cases[] = {
      {"mesh.obj", MeshFormat::Obj, "#"},
      {"mesh.off", MeshFormat::Off, "OFF\n"},
      {"ascii.ply", MeshFormat::PlyAscii, "ply\nformat ascii 1.0\n"},
      {"binary.ply", MeshFormat::PlyBinary, "ply\nformat binary_little_endian 1.0\n"}};
  for (const Case& c : cases) {
    SECTION(c.name) {
      const std::string path = dir.file(c.name);
      write_soup(soup, path, c.format);
      CHECK(io_test::read_bytes(path).starts_with(c.header));
      const PolygonSoup back = read_soup(path);
      CHECK(back.n_faces() == soup.n_faces());
      CHECK(back.corners == soup.corners);
      CHECK(back.face_begin == soup.face_begin);
      CHECK(same_bits(back.positions, soup.positions));  // bit for bit, so -0.0 stays -0.0
    }
  }
}

TEST_CASE("the format follows the extension, .ply writes binary", "[io][format]") {
  CHECK(format_from_path("a/b.obj") == MeshFormat::Obj);
  CHECK(format_from_path("B.OFF") == MeshFormat::Off);
  CHECK(format_from_path("c.Ply") == MeshFormat::PlyBinary);
  CHECK_THROWS_AS(format_from_path("mesh.stl"), IOError);

  TempDir dir;
  const std::string path = dir.file("default.ply");
  write_soup(io_test::cube_soup(), path);
  CHECK(io_test::read_bytes(path).starts_with("ply\nformat binary_little_endian 1.0\n"));
  CHECK(read_soup(path) == io_test::cube_soup());
}

TEST_CASE("OBJ: v/vt/vn corners, negative indices, comments and groups", "[io][obj]") {
  TempDir dir;
  const std::string path = dir.file("sample.obj");
  io_test::write_bytes(path,
                       "# exported by hand\r\n"
                       "mtllib missing.mtl\r\n"
                       "o square\n"
                       "v 0 0 0\n"
                       "v 1.5 0 0\n"
                       "v 1.5 1 0 1.0\n"        // with a w
                       "v 0 1 0 0.5 0.5 0.5\n"  // with a colour
                       "vt 0 0\nvt 1 0\nvt 1 1\n"
                       "vn 0 0 1\n"
                       "g first\nusemtl red\n"
                       "f 1/1/1 2/2/1 3/3/1\n"
                       "s off\n"
                       "  f\t-4//1 -2//1 -1//1  \n"  // relative, indented, trailing blanks
                       "g second\n"
                       "f 1/1 3/3 4/2 2/2\n"
                       "v 2 2 2\n"
                       "f -1 1 2 3 4\n");
  const PolygonSoup soup = read_soup(path);
  REQUIRE(soup.positions.size() == 5);
  CHECK(soup.positions[1] == glm::dvec3(1.5, 0, 0));
  CHECK(soup.positions[3] == glm::dvec3(0, 1, 0));
  REQUIRE(soup.n_faces() == 4);
  CHECK(std::vector<Index>(soup.face(0).begin(), soup.face(0).end()) ==
        std::vector<Index>{0, 1, 2});
  CHECK(std::vector<Index>(soup.face(1).begin(), soup.face(1).end()) ==
        std::vector<Index>{0, 2, 3});
  CHECK(std::vector<Index>(soup.face(2).begin(), soup.face(2).end()) ==
        std::vector<Index>{0, 2, 3, 1});
  CHECK(std::vector<Index>(soup.face(3).begin(), soup.face(3).end()) ==
        std::vector<Index>{4, 0, 1, 2, 3});
}

TEST_CASE("OBJ: a face may name vertices defined after it; a BOM is skipped", "[io][obj]") {
  TempDir dir;
  const std::string path = dir.file("forward.obj");
  io_test::write_bytes(path,
                       "\xEF\xBB\xBF"
                       "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0");  // no final newline
  const PolygonSoup soup = read_soup(path);
  CHECK(soup.positions.size() == 3);
  CHECK(soup.n_faces() == 1);
}

TEST_CASE("OFF: comments, colours, counts on the keyword line or without keyword", "[io][off]") {
  TempDir dir;
  const std::string expected_faces = "0 1 2 | 0 2 3";
  auto faces_of = [](const PolygonSoup& s) {
    std::string out;
    for (std::size_t f = 0; f < s.n_faces(); ++f) {
      if (f) out += " | ";
      for (std::size_t k = 0; k < s.face(f).size(); ++k) {
        if (k) out += ' ';
        out += std::to_string(s.face(f)[k]);
      }
    }
    return out;
  };
  SECTION("comments everywhere, blank lines, CRLF") {
    io_test::write_bytes(dir.file("a.off"),
                         "# leading comment\r\nOFF # keyword\r\n# counts next\r\n4 2 0\r\n"
                         "0 0 0 # vertex 0\r\n1 0 0\r\n\r\n1 1 0\r\n0 1 0\r\n"
                         "3 0 1 2\r\n3 0 2 3 255 0 0\r\n# trailing comment\r\n");
    const PolygonSoup soup = read_soup(dir.file("a.off"));
    CHECK(soup.positions.size() == 4);
    CHECK(soup.positions[2] == glm::dvec3(1, 1, 0));
    CHECK(faces_of(soup) == expected_faces);
  }
  SECTION("COFF with counts on the keyword line") {
    io_test::write_bytes(dir.file("b.off"),
                         "COFF 4 2 5\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                         "1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n3 0 1 2\n3 0 2 3\n");
    const PolygonSoup soup = read_soup(dir.file("b.off"));
    CHECK(soup.positions.size() == 4);
    CHECK(faces_of(soup) == expected_faces);
  }
  SECTION("no keyword, only the counts") {
    io_test::write_bytes(dir.file("c.off"), "4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3");
    CHECK(faces_of(read_soup(dir.file("c.off"))) == expected_faces);
  }
}

TEST_CASE("PLY ASCII: extra properties, other elements, int list counts", "[io][ply]") {
  TempDir dir;
  const std::string path = dir.file("sample.ply");
  io_test::write_bytes(path,
                       "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info nothing\r\n"
                       "element vertex 4\r\nproperty double x\r\nproperty float nx\r\n"
                       "property double y\r\nproperty double z\r\nproperty list uchar float uv\r\n"
                       "property uchar red\r\n"
                       "element face 2\r\nproperty int material\r\n"
                       "property list int int vertex_index\r\nproperty list uchar int corners\r\n"
                       "element material 1\r\nproperty list uchar uchar name\r\nend_header\r\n"
                       "0.1 1 0 0 2 0.5 0.5 255\r\n1 1 0 0 0 0\r\n"
                       "1 1 1 0 1 0.25 7\r\n0 1 1 0.30000000000000004 0 12\r\n"
                       "7 3 0 1 2 0\r\n8 4 0 1 2 3 2 9 9\r\n"
                       "3 65 66 67\r\n");
  const PolygonSoup soup = read_soup(path);
  REQUIRE(soup.positions.size() == 4);
  CHECK(soup.positions[0] == glm::dvec3(0.1, 0, 0));
  CHECK(soup.positions[3] == glm::dvec3(0, 1, 0.30000000000000004));
  REQUIRE(soup.n_faces() == 2);
  CHECK(soup.face(1).size() == 4);
  CHECK(soup.face(1)[3] == 3);
}

TEST_CASE("PLY ASCII: the face element may come before the vertex element", "[io][ply]") {
  TempDir dir;
  const std::string path = dir.file("faces_first.ply");
  io_test::write_bytes(
      path,
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar uint vertex_indices\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n3 2 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  const PolygonSoup soup = read_soup(path);
  CHECK(soup.positions.size() == 3);
  REQUIRE(soup.n_faces() == 1);
  CHECK(soup.face(0)[0] == 2);
}

TEST_CASE("PLY binary: float coordinates, colours, skipped lists and elements", "[io][ply]") {
  TempDir dir;
  const std::string path = dir.file("float.ply");
  Bytes b(
      "ply\nformat binary_little_endian 1.0\ncomment float coordinates\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property list uchar float uv\n"
      "element face 2\nproperty list int int vertex_index\nproperty uchar flags\n"
      "element edge 1\nproperty int vertex1\nproperty short vertex2\nend_header\n");
  const float xyz[4][3] = {{0.1f, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, -2.5f}};
  for (int v = 0; v < 4; ++v) {
    b.put(xyz[v][0]).put(xyz[v][1]).put(xyz[v][2]);
    b.put<std::uint8_t>(10).put<std::uint8_t>(20).put<std::uint8_t>(30);
    b.put<std::uint8_t>(2).put(0.5f).put(0.25f);
  }
  b.put<std::int32_t>(3)
      .put<std::int32_t>(0)
      .put<std::int32_t>(1)
      .put<std::int32_t>(2)
      .put<std::uint8_t>(1);
  b.put<std::int32_t>(3)
      .put<std::int32_t>(0)
      .put<std::int32_t>(2)
      .put<std::int32_t>(3)
      .put<std::uint8_t>(0);
  b.put<std::int32_t>(0).put<std::int16_t>(1);
  io_test::write_bytes(path, b.str());
  const PolygonSoup soup = read_soup(path);
  REQUIRE(soup.positions.size() == 4);
  CHECK(soup.positions[0].x == double(0.1f));  // the float's value, exactly
  CHECK(soup.positions[3] == glm::dvec3(0, 1, -2.5));
  REQUIRE(soup.n_faces() == 2);
  CHECK(soup.face(1)[2] == 3);
}

TEST_CASE("PLY binary big-endian: double coordinates, uint indices", "[io][ply]") {
  TempDir dir;
  const std::string path = dir.file("big.ply");
  Bytes b(
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nelement face 1\n"
      "property list uchar uint vertex_indices\nend_header\n",
      /*is_big_endian=*/true);
  b.put(0.1).put(0.2).put(0.3).put(1.0).put(0.0).put(0.0).put(0.0).put(1.0).put(1e-300);
  b.put<std::uint8_t>(3).put<std::uint32_t>(0).put<std::uint32_t>(1).put<std::uint32_t>(2);
  io_test::write_bytes(path, b.str());
  const PolygonSoup soup = read_soup(path);
  REQUIRE(soup.positions.size() == 3);
  CHECK(soup.positions[0] == glm::dvec3(0.1, 0.2, 0.3));
  CHECK(soup.positions[2].z == 1e-300);
  CHECK(soup.n_faces() == 1);
}

TEST_CASE("read_mesh builds the file's mesh, write_mesh writes it back", "[io][mesh]") {
  TempDir dir;
  const std::string path = dir.file("cube.off");
  write_soup(io_test::cube_soup(), path);
  BuildResult built = read_mesh(path);
  const ValidationReport report = validate(built.mesh);
  INFO(report.summary());
  CHECK(report.ok());
  CHECK(built.mesh.n_vertices() == 8);
  CHECK(built.mesh.n_edges() == 12);
  CHECK(built.mesh.n_faces() == 6);

  const std::string copy = dir.file("copy.obj");
  write_mesh(built.mesh, copy);
  CHECK(read_soup(copy) == to_soup(built.mesh));
}

TEST_CASE("read_mesh names the file, the first problem's face and the problem count",
          "[io][mesh]") {
  TempDir dir;
  const std::string path = dir.file("fan.obj");
  // Three triangles on the edge (1, 2), plus a face repeating a vertex: 2+ problems.
  io_test::write_bytes(path,
                       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\n"
                       "f 1 2 3\nf 2 3 4\nf 3 2 5\nf 1 1 4\n");
  try {
    read_mesh(path);
    FAIL("read_mesh accepted a non-manifold file");
  } catch (const IOError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::StartsWith(path + ":face "));
    CHECK_THAT(message, Catch::Contains("(line "));
    CHECK_THAT(message, Catch::Contains("more problem"));
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("write_soup refuses a soup whose file would not read back", "[io][write]") {
  TempDir dir;
  PolygonSoup soup = io_test::cube_soup();
  SECTION("index out of range") {
    soup.add_face({0, 1, 99});
    CHECK_THROWS_AS(write_soup(soup, dir.file("bad.obj")), InvalidInput);
  }
  SECTION("a face of two corners") {
    soup.add_face({0, 1});
    CHECK_THROWS_AS(write_soup(soup, dir.file("bad.off")), InvalidInput);
  }
  SECTION("a non-finite coordinate") {
    soup.positions[3].y = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(write_soup(soup, dir.file("bad.ply")), InvalidInput);
  }
  SECTION("a directory that does not exist") {
    const std::string path = dir.file("no/such/dir/mesh.obj");
    CHECK_THROWS_WITH(write_soup(soup, path),
                      Catch::StartsWith(path + ": cannot open file for writing"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.obj")));
}
