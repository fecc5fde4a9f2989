#pragma once
// Helpers for the io tests: a per-test temporary directory, raw file access, a byte
// builder for binary PLY samples, and the shared sample soups.

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "mesh/io.h"

namespace io_test {

// A fresh directory under the system's temporary directory, removed with everything in it
// when the test ends. Its name holds the pid, a clock tick and a counter, so parallel runs
// never meet.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("dgp_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(tick) + "_" +
             std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Binary PLY bodies, little- or big-endian.
class Bytes {
 public:
  explicit Bytes(std::string header, bool is_big_endian = false)
      : bytes_(std::move(header)), is_big_endian_(is_big_endian) {}

  template <class T>
  Bytes& put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (is_big_endian_ != (std::endian::native == std::endian::big))
      std::reverse(raw, raw + sizeof(T));
    bytes_.append(raw, sizeof(T));
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  std::string bytes_;
  bool is_big_endian_;
};

// The message of the IOError that reading `path` throws; fails the test if it throws
// nothing or something else.
inline std::string io_error_of(const std::string& path) {
  try {
    dgp::read_soup(path);
  } catch (const dgp::IOError& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("not an IOError: " << e.what());
  }
  FAIL("read_soup(" << path << ") did not throw");
  return {};
}

// Triangles, quads and a pentagon on a few vertices (a soup, not necessarily a surface).
inline dgp::PolygonSoup mixed_soup(std::vector<glm::dvec3> positions) {
  dgp::PolygonSoup soup;
  soup.positions = std::move(positions);
  soup.add_face({0, 1, 2});
  soup.add_face({0, 2, 3, 4});
  soup.add_face({1, 2, 3, 4, 5});
  soup.add_face({5, 6, 7});
  soup.add_face({7, 6, 5, 4});
  return soup;
}

// A closed cube of 6 quads: builds into a valid mesh.
inline dgp::PolygonSoup cube_soup() {
  dgp::PolygonSoup soup;
  for (int i = 0; i < 8; ++i) soup.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  soup.add_face({0, 2, 3, 1});
  soup.add_face({4, 5, 7, 6});
  soup.add_face({0, 1, 5, 4});
  soup.add_face({2, 6, 7, 3});
  soup.add_face({0, 4, 6, 2});
  soup.add_face({1, 3, 7, 5});
  return soup;
}

}  // namespace io_test
