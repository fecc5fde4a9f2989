// The readers' fast paths: one pass over the bytes in memory, numbers parsed in place with
// std::from_chars, arrays sized from the header's counts (OFF, PLY) or a counting pass
// (OBJ); no lines or tokens are cut out first. They accept only well-formed files in the
// common forms and give up (return false) at the first byte they do not expect; the exact
// reader then reads the file again and names the problem, so every message, every rule
// and every accepted variant stays the exact reader's.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <climits>

#include "mesh/big_array.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// A position in the text and the few moves every fast reader makes.
struct TextCursor {
  const char* p;
  const char* end;

  bool at_end() const { return p == end; }
  bool at_token_end() const { return p == end || is_space(*p); }
  void skip_blanks() {
    while (p != end && is_blank(*p)) ++p;
  }
  void skip_space() {  // blanks and line breaks: empty lines between elements
    while (p != end && is_space(*p)) ++p;
  }
  // Consumes the line break ("\n", "\r\n", "\r") after optional blanks; false on content.
  bool end_line() {
    skip_blanks();
    if (p == end) return true;
    if (*p == '\n') {
      ++p;
      return true;
    }
    if (*p != '\r') return false;
    ++p;
    if (p != end && *p == '\n') ++p;
    return true;
  }
  template <class T>
  bool number(T& out) {
    skip_blanks();
    const auto [ptr, ec] = std::from_chars(p, end, out);
    if (ec != std::errc() || ptr == p) return false;
    p = ptr;
    return at_token_end();
  }
  bool finite(double& out) { return number(out) && std::isfinite(out); }
  // Any number up to the end of the line (colours, weights): false on anything else.
  bool numbers_to_line_end() {
    for (;;) {
      skip_blanks();
      if (p == end || *p == '\n' || *p == '\r') return end_line();
      double ignored = 0;
      if (!number(ignored)) return false;
    }
  }
  // The rest of a comment or name line; false on a control byte, as the exact reader says.
  bool skip_text_line() {
    for (; p != end && *p != '\n' && *p != '\r'; ++p) {
      const auto u = static_cast<unsigned char>(*p);
      if ((u < 0x20 && u != '\t') || u == 0x7f) return false;
    }
    return end_line();
  }
  std::string_view keyword() {
    const char* begin = p;
    while (p != end && !is_space(*p)) ++p;
    return {begin, std::size_t(p - begin)};
  }
};

void clear(PolygonSoup& soup) {
  soup.positions.clear();
  soup.corners.clear();
  soup.face_begin.assign(1, 0);
}

bool fast_off(TextCursor& in, std::uint64_t n_vertices, std::uint64_t n_faces, PolygonSoup& soup) {
  for (std::uint64_t v = 0; v < n_vertices; ++v) {
    in.skip_space();
    glm::dvec3 p;
    if (!in.finite(p.x) || !in.finite(p.y) || !in.finite(p.z) || !in.numbers_to_line_end())
      return false;
    soup.positions.push_back(p);
  }
  for (std::uint64_t f = 0; f < n_faces; ++f) {
    in.skip_space();
    std::uint32_t degree = 0;
    if (!in.number(degree) || degree < 3) return false;
    for (std::uint32_t k = 0; k < degree; ++k) {
      std::uint32_t index = 0;
      if (!in.number(index) || index >= n_vertices) return false;
      soup.corners.push_back(index);
    }
    if (!in.numbers_to_line_end()) return false;
    soup.face_begin.push_back(soup.corners.size());
  }
  in.skip_space();
  return in.at_end();
}

// Vertex, face and corner counts of an OBJ text, to size the arrays before the real pass.
// Only an estimate for odd files (the real pass decides), never more than the bytes allow.
struct ObjCounts {
  std::size_t vertices = 0, faces = 0, corners = 0;
};

ObjCounts count_obj(std::string_view text) {
  ObjCounts counts;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p != end) {
    while (p != end && is_blank(*p)) ++p;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
    if (eol == nullptr) eol = end;
    if (eol - p >= 2 && is_blank(p[1])) {
      if (*p == 'v') ++counts.vertices;
      if (*p == 'f') {
        ++counts.faces;
        for (const char* q = p + 1; q + 1 < eol; ++q)
          counts.corners += is_blank(*q) && !is_space(q[1]);
      }
    }
    p = eol == end ? end : eol + 1;
  }
  return counts;
}

// "f a b c ...": plain vertex indices only (1-based, or negative = relative).
bool obj_face(TextCursor& in, PolygonSoup& soup, std::int64_t& max_index) {
  const auto n_before = static_cast<std::int64_t>(soup.positions.size());
  std::size_t degree = 0;
  for (;;) {
    in.skip_blanks();
    if (in.at_end() || *in.p == '\n' || *in.p == '\r') break;
    std::int64_t v = 0;
    if (!in.number(v) || v == 0 || v > INT_MAX || v < -INT_MAX) return false;
    if (v < 0 && -v > n_before) return false;
    max_index = std::max(max_index, v);
    soup.corners.push_back(static_cast<Index>(v < 0 ? n_before + v : v - 1));
    ++degree;
  }
  if (degree < 3 || !in.end_line()) return false;
  soup.face_begin.push_back(soup.corners.size());
  return true;
}

bool obj_statement(TextCursor& in, PolygonSoup& soup, std::int64_t& max_index) {
  if (*in.p == '#') return in.skip_text_line();
  const std::string_view key = in.keyword();
  if (key == "v") {
    glm::dvec3 p;
    if (!in.finite(p.x) || !in.finite(p.y) || !in.finite(p.z)) return false;
    for (int extra = 0; extra < 4; ++extra) {
      in.skip_blanks();
      double w = 0;
      if (in.at_token_end()) break;
      if (!in.finite(w)) return false;
    }
    if (!in.end_line() || soup.positions.size() >= static_cast<std::size_t>(INT_MAX)) return false;
    soup.positions.push_back(p);
    return true;
  }
  if (key == "f") return obj_face(in, soup, max_index);
  if (key == "vt" || key == "vn") return in.numbers_to_line_end();
  if (key == "g" || key == "o" || key == "s" || key == "usemtl" || key == "mtllib")
    return in.skip_text_line();
  return false;
}

// The binary PLY scalars the fast path reads directly; anything else goes to decode_scalar.
double load_scalar(PlyScalar type, const unsigned char* bytes) {
  if (type == PlyScalar::Float64) {
    double d;
    std::memcpy(&d, bytes, sizeof d);
    return d;
  }
  if (type == PlyScalar::Float32) {
    float f;
    std::memcpy(&f, bytes, sizeof f);
    return f;
  }
  return decode_scalar(type, bytes);
}

// Bytes of one item of an element made only of scalars, or 0 if it has a list.
std::size_t fixed_stride(const PlyElement& e) {
  std::size_t stride = 0;
  for (const PlyProperty& p : e.properties) {
    if (p.is_list) return 0;
    stride += scalar_size(p.type);
  }
  return stride;
}

bool ply_vertices(const PlyHeader& h, const PlyElement& e, std::string_view& body,
                  PolygonSoup& soup) {
  const std::size_t stride = fixed_stride(e);
  if (stride == 0 || body.size() / stride < e.count) return false;
  std::size_t offset[3];
  PlyScalar type[3];
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t at = 0;
    for (std::size_t k = 0; k < h.xyz[axis]; ++k) at += scalar_size(e.properties[k].type);
    offset[axis] = at;
    type[axis] = e.properties[h.xyz[axis]].type;
  }
  reserve_huge(soup.positions, e.count);
  const auto* item = reinterpret_cast<const unsigned char*>(body.data());
  for (std::uint64_t v = 0; v < e.count; ++v, item += stride) {
    glm::dvec3 p;
    for (int axis = 0; axis < 3; ++axis) {
      p[axis] = load_scalar(type[axis], item + offset[axis]);
      if (!std::isfinite(p[axis])) return false;
    }
    soup.positions.push_back(p);
  }
  body.remove_prefix(e.count * stride);
  return true;
}

// Faces whose only list is the index list, of integral count and index types.
bool ply_faces(const PlyHeader& h, const PlyElement& e, std::uint64_t n_vertices,
               std::string_view& body, PolygonSoup& soup) {
  std::size_t before = 0, after = 0;  // bytes of the scalars before and after the list
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& p = e.properties[k];
    if (k == h.index_list) continue;
    if (p.is_list) return false;
    (k < h.index_list ? before : after) += scalar_size(p.type);
  }
  const PlyProperty& list = e.properties[h.index_list];
  if (!is_integral(list.count_type) || !is_integral(list.type)) return false;
  const std::size_t count_size = scalar_size(list.count_type), index_size = scalar_size(list.type);
  const bool is_int32 = index_size == 4;
  reserve_huge(soup.face_begin, e.count + 1);
  reserve_huge(soup.corners, std::min<std::uint64_t>(3 * e.count, body.size() / index_size));
  const auto* p = reinterpret_cast<const unsigned char*>(body.data());
  const auto* const end = p + body.size();
  for (std::uint64_t f = 0; f < e.count; ++f) {
    if (std::size_t(end - p) < before + count_size) return false;
    p += before;
    const double degree = decode_scalar(list.count_type, p);
    p += count_size;
    if (degree < 3 || degree > double(std::size_t(end - p) / index_size)) return false;
    const auto n = static_cast<std::size_t>(degree);
    for (std::size_t k = 0; k < n; ++k, p += index_size) {
      std::int64_t v;
      if (is_int32 && list.type == PlyScalar::Int32) {
        std::int32_t i;
        std::memcpy(&i, p, 4);
        v = i;
      } else if (is_int32) {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        v = u;
      } else {
        v = static_cast<std::int64_t>(decode_scalar(list.type, p));
      }
      if (v < 0 || std::uint64_t(v) >= n_vertices) return false;
      soup.corners.push_back(static_cast<Index>(v));
    }
    if (std::size_t(end - p) < after) return false;
    p += after;
    soup.face_begin.push_back(soup.corners.size());
  }
  body.remove_prefix(std::size_t(p - reinterpret_cast<const unsigned char*>(body.data())));
  return true;
}

}  // namespace

bool fast_read_off_body(std::string_view body, std::uint64_t n_vertices, std::uint64_t n_faces,
                        PolygonSoup& soup) {
  TextCursor in{body.data(), body.data() + body.size()};
  reserve_huge(soup.corners, std::min<std::uint64_t>(3 * n_faces, body.size() / 2));
  if (fast_off(in, n_vertices, n_faces, soup)) return true;
  clear(soup);
  return false;
}

bool fast_read_obj(std::string_view text, PolygonSoup& soup) {
  const ObjCounts counts = count_obj(text);
  reserve_huge(soup.positions, counts.vertices);
  reserve_huge(soup.corners, counts.corners);
  reserve_huge(soup.face_begin, counts.faces + 1);
  TextCursor in{text.data(), text.data() + text.size()};
  std::int64_t max_index = 0;
  for (in.skip_space(); !in.at_end(); in.skip_space()) {
    if (!obj_statement(in, soup, max_index)) {
      clear(soup);
      return false;
    }
  }
  if (max_index > static_cast<std::int64_t>(soup.positions.size())) {
    clear(soup);
    return false;
  }
  return true;
}

bool fast_read_ply_binary(const PlyHeader& header, std::string_view data, PolygonSoup& soup) {
  if (header.encoding != PlyEncoding::BinaryLittleEndian ||
      std::endian::native != std::endian::little)
    return false;
  std::string_view body = data.substr(header.body_begin);
  const std::uint64_t n_vertices = header.elements[header.vertex_element].count;
  bool is_read = true;
  for (std::size_t i = 0; is_read && i < header.elements.size(); ++i) {
    const PlyElement& e = header.elements[i];
    if (i == header.vertex_element) {
      is_read = ply_vertices(header, e, body, soup);
    } else if (i == header.face_element) {
      is_read = ply_faces(header, e, n_vertices, body, soup);
    } else if (!e.properties.empty()) {
      const std::size_t stride = fixed_stride(e);
      is_read = stride != 0 && body.size() / stride >= e.count;
      if (is_read) body.remove_prefix(e.count * stride);
    }
  }
  if (is_read && body.find_first_not_of(" \t\r\n") == std::string_view::npos) return true;
  clear(soup);
  return false;
}

}  // namespace dgp::detail
