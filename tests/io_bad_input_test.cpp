// Protects the readers against bad files: every kind of bad input gives one IOError line
// naming the file and the line or element, and seeded mutations of valid files never
// crash, hang or throw anything but IOError.

#include <limits>
#include <sys/stat.h>
#include <sys/wait.h>

#include "io_test_util.h"

using namespace dgp;
using Catch::Contains;
using io_test::Bytes;
using io_test::TempDir;

namespace {

struct BadFile {
  const char* name;  // its extension picks the reader
  std::string bytes;
  std::vector<std::string> expected;  // substrings of the message, after "path:"
};

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const char* const kPlyAsciiHead =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const char* const kPlyBinaryHead =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nproperty uchar flags\nend_header\n";

// Three vertices, then one face with the given count and indices, then its flags byte.
std::string binary_triangle(float y1, std::uint8_t count, std::vector<std::int32_t> indices,
                            bool has_flags = true) {
  Bytes b(kPlyBinaryHead);
  b.put(0.f).put(0.f).put(0.f).put(1.f).put(y1).put(0.f).put(0.f).put(1.f).put(0.f);
  b.put(count);
  for (std::int32_t i : indices) b.put(i);
  if (has_flags) b.put<std::uint8_t>(0);
  return b.str();
}

std::vector<BadFile> obj_cases() {
  const std::string t = kTriangleObj;
  return {
      {"elf.obj",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10),
       {"line 1", "unexpected byte 0x7f"}},
      {"words.obj", t + "hello world\n", {"line 4", "unknown statement 'hello'"}},
      {"nan.obj", "v 0 0 0\nv 1 nan 0\n", {"line 2", "vertex 1: coordinate is not finite"}},
      {"inf.obj", "v 1e999 0 0\n", {"line 1", "vertex 0: coordinate is not finite"}},
      {"short_vertex.obj", "v 1 2\n", {"line 1", "vertex 0: expected 'v x y z'"}},
      {"bad_number.obj", "v 0 0 0\nv 1 2 x\n", {"line 2", "vertex 1: 'x' is not a number"}},
      {"range.obj", t + "f 1 2 3\nf 1 2 7\n", {"line 5", "face 1: vertex index 7 is out of range"}},
      {"relative.obj", t + "f -1 -2 -4\n", {"line 4", "face 0: relative index -4"}},
      {"zero.obj", t + "f 0 1 2\n", {"line 4", "face 0: corner '0' is not a valid index"}},
      {"two_corners.obj", t + "f 1 2\n", {"line 4", "face 0: has 2 corners"}},
      {"huge_index.obj", t + "f 1 2 99999999999\n", {"line 4", "is not a valid index"}},
      {"slashes.obj", t + "f 1/1/1/1 2 3\n", {"line 4", "too many '/'"}},
      {"tinyobj_error.obj", t + "l 1 0\n", {"line 4", "tinyobjloader"}},
  };
}

std::vector<BadFile> off_cases() {
  const std::string wide = "0.0000000000 0.0000000000 0.0000000000\n";
  const std::string tri = "OFF\n3 1 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n";  // + a face line
  return {
      {"absurd.off", "OFF\n1000000000000 1 0\n0 0 0\n", {"line 2", "1000000000000 vertices"}},
      {"short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", {"line 2", "truncated"}},
      {"truncated.off", "OFF\n3 1 0\n" + wide + wide, {"vertex 2", "file ends before this vertex"}},
      {"no_faces.off",
       "OFF\n3 1 0\n" + wide + wide + wide,
       {"face 0", "file ends before this face"}},
      {"nan.off",
       "OFF\n3 1 0\n0 0 0\n1 -nan 0\n0 1 0\n3 0 1 2\n",
       {"line 4", "vertex 1: coordinate is not finite"}},
      {"range.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
       {"line 6", "face 0: vertex index 9 is out of range"}},
      {"few.off", tri + "3 0 1\n", {"line 6", "face 0: announces 3 corners but lists 2"}},
      {"degenerate.off", tri + "2 0 1\n", {"line 6", "face 0: has 2 corners"}},
      {"garbage.off",
       "OFF\n3 1 0\n" + wide + std::string("\x01\x02\xff\0", 4) + wide,
       {"line 4", "unexpected byte 0x01"}},
      {"four_d.off", "4OFF\n1 0 0\n0 0 0 0\n", {"line 1", "not supported"}},
      {"trailing.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
       {"line 7", "after the last face"}},
      {"words.off", "hello there\n", {"line 1", "expected 'OFF' or the counts"}},
      {"comments.off", "# nothing but a comment\n", {"header", "no header"}},
  };
}

std::vector<BadFile> ply_cases() {
  const std::string a = kPlyAsciiHead;
  return {
      {"stl.ply", "solid cube\nfacet normal 0 0 1\n", {"header", "not a PLY file"}},
      {"no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", {"header", "no 'end_header'"}},
      {"type.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n0\n",
       {"header", "line 4", "unknown property type 'flaot'"}},
      {"version.ply", "ply\nformat ascii 2.0\nend_header\n", {"header", "line 2", "version"}},
      {"no_z.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 "
       "0\n",
       {"header", "'z'"}},
      {"no_list.ply",
       a.substr(0, a.find("property list")) +
           "property int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0\n",
       {"header", "vertex_indices"}},
      {"absurd.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n\x01\x02\x03\x04",
       {"header", "1000000000000 items"}},
      {"absurd_list.ply", binary_triangle(0, 200, {0, 1, 2}), {"face 0", "announces 200 values"}},
      {"truncated.ply",
       binary_triangle(0, 3, {0, 1, 2}, false),
       {"face 0", "file ends inside this element"}},
      {"nan_binary.ply",
       binary_triangle(std::numeric_limits<float>::infinity(), 3, {0, 1, 2}),
       {"vertex 1", "coordinate is not finite"}},
      {"range_binary.ply",
       binary_triangle(0, 3, {0, 5, 2}),
       {"face 0", "vertex index 5 is out of range"}},
      {"negative.ply",
       binary_triangle(0, 3, {0, -1, 2}),
       {"face 0", "vertex index -1 is out of range"}},
      {"trailing_binary.ply",
       binary_triangle(0, 3, {0, 1, 2}) + "XYZ",
       {"byte ", "after the last element"}},
      {"short_face.ply", binary_triangle(0, 2, {0, 1}), {"face 0", "has 2 corners"}},
      {"nan_ascii.ply",
       a + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
       {"line 11", "vertex 1: coordinate is not finite"}},
      {"word_ascii.ply",
       a + "0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n",
       {"line 11", "vertex 1: property 'y' is not a valid float"}},
      {"count_ascii.ply",
       a + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
       {"line 13", "face 0", "not a valid uchar"}},
      {"trailing.ply",
       a + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
       {"line 14", "after the last element"}},
      {"truncated_ascii.ply", a + "0 0 0\n1 0 0\n0 1 0\n3 0 1", {"face 0", "truncated"}},
  };
}

void check_message(const std::string& path, const std::vector<std::string>& expected) {
  const std::string message = io_test::io_error_of(path);
  INFO(message);
  CHECK_THAT(message, Catch::StartsWith(path + ":"));
  for (const std::string& part : expected) CHECK_THAT(message, Contains(part));
  CHECK(message.find('\n') == std::string::npos);  // one line
}

void check_cases(const std::vector<BadFile>& cases) {
  TempDir dir;
  for (const BadFile& c : cases) {
    SECTION(c.name) {
      io_test::write_bytes(dir.file(c.name), c.bytes);
      check_message(dir.file(c.name), c.expected);
    }
  }
}

}  // namespace

TEST_CASE("bad OBJ files give one IOError naming the file and line", "[io][bad][obj]") {
  check_cases(obj_cases());
}

TEST_CASE("bad OFF files give one IOError naming the file and line or element", "[io][bad][off]") {
  check_cases(off_cases());
}

TEST_CASE("bad PLY files give one IOError naming the file and header, line or element",
          "[io][bad][ply]") {
  check_cases(ply_cases());
}

TEST_CASE("files that cannot be read give one IOError naming the file", "[io][bad][file]") {
  TempDir dir;
  SECTION("empty file, in every format") {
    for (const char* name : {"empty.obj", "empty.off", "empty.ply"}) {
      io_test::write_bytes(dir.file(name), "");
      check_message(dir.file(name), {"file is empty"});
    }
  }
  SECTION("a directory") {
    std::filesystem::create_directory(dir.file("dir.obj"));
    check_message(dir.file("dir.obj"), {"is a directory"});
  }
  SECTION("a missing file") { check_message(dir.file("missing.off"), {"no such file"}); }
  SECTION("an unknown extension") {
    io_test::write_bytes(dir.file("mesh.stl"), "solid\n");
    check_message(dir.file("mesh.stl"), {"unknown extension '.stl'"});
    io_test::write_bytes(dir.file("mesh"), "v 0 0 0\n");
    check_message(dir.file("mesh"), {"unknown extension (none)"});
  }
  SECTION("a FIFO is refused, not waited on") {
    REQUIRE(::mkfifo(dir.file("pipe.obj").c_str(), 0600) == 0);
    check_message(dir.file("pipe.obj"), {"not a regular file"});
  }
}

// Root reads any file, so as root the check runs in a child that drops to "nobody".
TEST_CASE("an unreadable file gives an IOError naming the file", "[io][bad][file]") {
  TempDir dir;
  const std::string path = dir.file("secret.obj");
  io_test::write_bytes(path, kTriangleObj);
  std::filesystem::permissions(path, std::filesystem::perms::none);
  if (::geteuid() != 0) {
    check_message(path, {"cannot open file", "Permission denied"});
    return;
  }
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(77);
    try {
      read_soup(path);
    } catch (const IOError& e) {
      const std::string m = e.what();
      ::_exit(m.starts_with(path + ":") && m.find("Permission denied") != std::string::npos ? 0
                                                                                            : 1);
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(3);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) {
    WARN("cannot drop root privileges here; the permission check was not exercised");
    return;
  }
  CHECK(WEXITSTATUS(status) == 0);  // 1: wrong message, 2: not an IOError, 3: no error
}

namespace {

// Valid files of every format, with the features the readers branch on.
std::vector<std::pair<std::string, std::string>> fuzz_bases(const TempDir& dir) {
  std::vector<std::pair<std::string, std::string>> bases;
  const std::pair<const char*, MeshFormat> written[] = {{"base.obj", MeshFormat::Obj},
                                                        {"base.off", MeshFormat::Off},
                                                        {"ascii.ply", MeshFormat::PlyAscii},
                                                        {"binary.ply", MeshFormat::PlyBinary}};
  for (const auto& [name, format] : written) {
    write_soup(io_test::cube_soup(), dir.file(name), format);
    bases.emplace_back(name, io_test::read_bytes(dir.file(name)));
  }
  bases.emplace_back("hand.obj",
                     std::string(kTriangleObj) +
                         "# c\nvt 0 0\nvn 0 0 1\ng a\nf 1/1/1 2/1/1 3/1/1\nf -3//1 -1//1 -2//1\n");
  bases.emplace_back("hand.off",
                     "# c\nCOFF 3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2 9\n");
  bases.emplace_back("hand.ply", binary_triangle(1, 3, {0, 1, 2}));
  return bases;
}

enum class Mutation { FlipBytes, Truncate, InsertGarbage, DuplicateLine, DeleteLine };
constexpr Mutation kMutations[] = {Mutation::FlipBytes, Mutation::Truncate, Mutation::InsertGarbage,
                                   Mutation::DuplicateLine, Mutation::DeleteLine};

std::string mutate(std::string bytes, Mutation kind, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  const char* const tokens[] = {
      "-1",         "nan", "1e999",        "99999999999",      "#", "\n", "f ", "v ", "0",
      "4294967295", "/",   "end_header\n", "element face 7\n", " ", "\r"};
  switch (kind) {
    case Mutation::FlipBytes:
      for (std::size_t k = 1 + pick(3); k > 0; --k)
        bytes[pick(bytes.size() - 1)] = static_cast<char>(rng());
      break;
    case Mutation::Truncate: bytes.resize(pick(bytes.size() - 1)); break;
    case Mutation::InsertGarbage: {
      std::string garbage;
      if (rng() % 2) {
        for (std::size_t k = 1 + pick(15); k > 0; --k) garbage += static_cast<char>(rng());
      } else {
        garbage = tokens[pick(std::size(tokens) - 1)];
      }
      bytes.insert(pick(bytes.size()), garbage);
      break;
    }
    case Mutation::DuplicateLine:
    case Mutation::DeleteLine: {
      const std::size_t begin = bytes.rfind('\n', pick(bytes.size() - 1));
      const std::size_t start = begin == std::string::npos ? 0 : begin + 1;
      const std::size_t end = std::min(bytes.find('\n', start), bytes.size() - 1) + 1;
      const std::string line = bytes.substr(start, end - start);
      if (kind == Mutation::DuplicateLine)
        bytes.insert(start, line);
      else
        bytes.erase(start, end - start);
      break;
    }
  }
  return bytes;
}

}  // namespace

TEST_CASE("fuzz: mutated files read or throw IOError, quickly, never anything else", "[io][fuzz]") {
  const std::uint64_t seed = 0x5eed10;
  std::mt19937_64 rng(seed);
  TempDir dir;
  constexpr int kRounds = 80;  // per base file and mutation
  double slowest = 0;
  std::size_t n_read = 0, n_refused = 0;
  for (const auto& [name, base] : fuzz_bases(dir)) {
    const std::string path = dir.file("fuzz_" + name);
    for (const Mutation kind : kMutations) {
      for (int round = 0; round < kRounds; ++round) {
        INFO("seed " << seed << ", base " << name << ", mutation " << int(kind) << ", round "
                     << round);
        std::filesystem::remove(path);  // a new file: truncating one makes ext4 flush on close
        io_test::write_bytes(path, mutate(base, kind, rng));
        const auto start = std::chrono::steady_clock::now();
        try {
          const PolygonSoup soup = read_soup(path);
          for (Index v : soup.corners) REQUIRE(v < soup.positions.size());
          ++n_read;
          read_mesh(path);  // the builder may refuse, but only through IOError
        } catch (const IOError& e) {
          ++n_refused;
          const std::string message = e.what();
          CHECK_THAT(message, Catch::StartsWith(path + ":"));
          CHECK(message.find('\n') == std::string::npos);
        } catch (const std::exception& e) {
          FAIL("not an IOError: " << e.what());
        }
        slowest = std::max(
            slowest,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
  }
  INFO("seed " << seed << ": " << n_read << " read, " << n_refused << " refused");
  CHECK(n_read > 0);     // some mutations are harmless (a duplicated comment, a flipped digit)
  CHECK(n_refused > 0);  // and most are not
  CHECK(slowest < 1.0);  // seconds, for files of under 1 KB: nothing close to a hang
}
