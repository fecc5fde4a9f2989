#include "grader/raw_dump.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include "mesh/errors.h"

namespace dgp::grader {
namespace {

constexpr char kMagic[8] = {'D', 'G', 'P', 'R', 'A', 'W', '0', '1'};
constexpr std::size_t kHeaderBytes = 8 + 3 * 8;
constexpr std::size_t kHalfedgeBytes = 4 * 4;
constexpr std::size_t kVertexBytes = 4 + 3 * 8;
constexpr std::size_t kFaceBytes = 4;

template <class T>
void put(std::vector<char>& out, const T& value) {
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

// Reads values from a byte buffer whose size was checked against the layout up front.
class Cursor {
 public:
  explicit Cursor(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

std::string record_name(char prefix, Index i) { return prefix + std::to_string(i); }

std::string index_name(Index i) {
  if (i == kNoIndex) return "none";
  if (i == kErased) return "erased";
  return std::to_string(i);
}

std::string halfedge_difference(const Mesh& a, const Mesh& b) {
  static const char* fields[] = {"next", "prev", "vertex", "face"};
  for (Index h = 0; h < a.halfedge_slots(); ++h) {
    const HalfedgeRecord& x = a.halfedge_record(h);
    const HalfedgeRecord& y = b.halfedge_record(h);
    const Index xs[] = {x.next, x.prev, x.vertex, x.face};
    const Index ys[] = {y.next, y.prev, y.vertex, y.face};
    for (int k = 0; k < 4; ++k) {
      if (xs[k] != ys[k]) {
        return record_name('h', h) + "'s " + fields[k] + " changed from " + index_name(xs[k]) +
               " to " + index_name(ys[k]);
      }
    }
  }
  return "";
}

}  // namespace

std::string raw_dump_bytes(const Mesh& mesh) {
  std::vector<char> out(kMagic, kMagic + 8);
  put(out, std::uint64_t(mesh.vertex_slots()));
  put(out, std::uint64_t(mesh.edge_slots()));
  put(out, std::uint64_t(mesh.face_slots()));
  for (Index h = 0; h < mesh.halfedge_slots(); ++h) {
    const HalfedgeRecord& r = mesh.halfedge_record(h);
    for (Index field : {r.next, r.prev, r.vertex, r.face}) put(out, std::uint32_t(field));
  }
  for (Index v = 0; v < mesh.vertex_slots(); ++v) {
    put(out, std::uint32_t(mesh.vertex_halfedge(v)));
    const glm::dvec3& p = mesh.vertex_position(v);
    for (int k = 0; k < 3; ++k) put(out, double(p[k]));
  }
  for (Index f = 0; f < mesh.face_slots(); ++f) put(out, std::uint32_t(mesh.face_halfedge(f)));
  return std::string(out.begin(), out.end());
}

void write_raw_dump(const Mesh& mesh, const std::filesystem::path& path) {
  const std::string bytes = raw_dump_bytes(mesh);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), std::streamsize(bytes.size()));
  if (!file) throw IOError(path.string(), "", "cannot be written");
}

Mesh read_raw_dump(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string name = path.string();
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw IOError(name, "", "cannot be read (missing?)");
  if (size < kHeaderBytes) throw IOError(name, "", "too short for a raw mesh dump");
  if (size > max_bytes)
    throw IOError(name, "", "larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream file(path, std::ios::binary);
  std::string bytes(size, '\0');
  file.read(bytes.data(), std::streamsize(size));
  if (!file) throw IOError(name, "", "cannot be read");
  return raw_dump_from_bytes(bytes, name);
}

Mesh raw_dump_from_bytes(std::string_view bytes, const std::string& name) {
  const std::size_t size = bytes.size();
  if (size < kHeaderBytes) throw IOError(name, "", "too short for a raw mesh dump");
  if (std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw IOError(name, "", "not a raw mesh dump (bad magic)");
  Cursor cursor(bytes);
  for (int k = 0; k < 8; ++k) cursor.get<char>();
  const auto v = cursor.get<std::uint64_t>(), e = cursor.get<std::uint64_t>(),
             f = cursor.get<std::uint64_t>();
  // Each count is bounded by the file size before any product is formed, so nothing overflows.
  if (v > size / kVertexBytes || e > size / (2 * kHalfedgeBytes) || f > size / kFaceBytes ||
      kHeaderBytes + 2 * e * kHalfedgeBytes + v * kVertexBytes + f * kFaceBytes != size) {
    throw IOError(name, "header",
                  "slot counts (" + std::to_string(v) + " vertices, " + std::to_string(e) +
                      " edges, " + std::to_string(f) + " faces) do not match the file size " +
                      std::to_string(size));
  }
  Mesh mesh;
  mesh.restore_sizes(v, e, f);
  for (Index h = 0; h < 2 * e; ++h) {
    HalfedgeRecord r;
    r.next = cursor.get<std::uint32_t>();
    r.prev = cursor.get<std::uint32_t>();
    r.vertex = cursor.get<std::uint32_t>();
    r.face = cursor.get<std::uint32_t>();
    mesh.restore_halfedge(h, r);
  }
  for (Index i = 0; i < v; ++i) {
    const Index halfedge = cursor.get<std::uint32_t>();
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) p[k] = cursor.get<double>();
    mesh.restore_vertex(i, halfedge, p);
  }
  for (Index i = 0; i < f; ++i) mesh.restore_face(i, cursor.get<std::uint32_t>());
  return mesh;
}

bool same_raw_records(const Mesh& a, const Mesh& b) { return first_raw_difference(a, b).empty(); }

std::string first_raw_difference(const Mesh& a, const Mesh& b) {
  auto count = [](std::size_t x, std::size_t y, const char* what) -> std::string {
    if (x == y) return "";
    return "the mesh has " + std::to_string(y > x ? y - x : x - y) +
           (y > x ? " more " : " fewer ") + what + " slots";
  };
  for (const std::string& s : {count(a.vertex_slots(), b.vertex_slots(), "vertex"),
                               count(a.edge_slots(), b.edge_slots(), "edge"),
                               count(a.face_slots(), b.face_slots(), "face")}) {
    if (!s.empty()) return s;
  }
  if (std::string s = halfedge_difference(a, b); !s.empty()) return s;
  for (Index v = 0; v < a.vertex_slots(); ++v) {
    if (a.vertex_halfedge(v) != b.vertex_halfedge(v))
      return record_name('v', v) + "'s halfedge changed from " + index_name(a.vertex_halfedge(v)) +
             " to " + index_name(b.vertex_halfedge(v));
    if (std::memcmp(&a.vertex_position(v), &b.vertex_position(v), sizeof(glm::dvec3)) != 0)
      return record_name('v', v) + "'s position changed";
  }
  for (Index f = 0; f < a.face_slots(); ++f) {
    if (a.face_halfedge(f) != b.face_halfedge(f))
      return record_name('f', f) + "'s halfedge changed from " + index_name(a.face_halfedge(f)) +
             " to " + index_name(b.face_halfedge(f));
  }
  return "";
}

}  // namespace dgp::grader
