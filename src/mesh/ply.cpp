// Stanford PLY: ASCII, binary little-endian and binary big-endian. Debian packages no PLY
// library, so this is our own parser. The header is parsed first and checked against the
// file size before anything is allocated; the body is read by one template over an ASCII
// or a binary source, so the two encodings share every check.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include <climits>

#include "mesh/errors.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

// Reads scalars from the binary body; every read checks the bytes are there.
class BinarySource {
 public:
  BinarySource(std::string_view data, std::size_t offset, bool is_big_endian)
      : data_(data),
        offset_(offset),
        is_swapped_(is_big_endian != (std::endian::native == std::endian::big)) {}

  PlyRead read(PlyScalar type, double& out) {
    const std::size_t size = scalar_size(type);
    if (data_.size() - pos_ < size) return PlyRead::End;
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, size);
    if (is_swapped_) std::reverse(bytes, bytes + size);
    pos_ += size;
    out = decode_scalar(type, bytes);
    return PlyRead::Ok;
  }
  bool can_hold(std::uint64_t n, PlyScalar type) const {
    return n <= (data_.size() - pos_) / scalar_size(type);
  }
  // Anything but a stray trailing newline after the last element is garbage.
  bool has_trailing_data() const {
    return data_.find_first_not_of(" \t\r\n", pos_) != std::string_view::npos;
  }
  std::string line_where() const { return {}; }
  std::string position() const { return "byte " + std::to_string(offset_ + pos_); }  // in the file

 private:
  std::string_view data_;
  std::size_t offset_;  // of data_ in the file
  std::size_t pos_ = 0;
  bool is_swapped_;
};

// Reads whitespace-separated scalars from the ASCII body, counting lines for messages.
class AsciiSource {
 public:
  AsciiSource(std::string_view data, std::size_t first_line) : data_(data), line_(first_line) {}

  PlyRead read(PlyScalar type, double& out) {
    std::string_view token;
    if (!next(token)) return PlyRead::End;
    if (is_integral(type)) {
      std::int64_t value = 0;
      if (!parse_int(token, value) || !fits(type, value)) return PlyRead::Bad;
      out = static_cast<double>(value);
      return PlyRead::Ok;
    }
    return parse_double(token, out) == NumberParse::NotANumber ? PlyRead::Bad : PlyRead::Ok;
  }
  bool can_hold(std::uint64_t n, PlyScalar) const { return n <= (data_.size() - pos_ + 1) / 2; }
  bool has_trailing_data() {
    std::string_view token;
    return next(token);
  }
  std::string line_where() const { return "line " + std::to_string(line_); }
  std::string position() const { return line_where(); }

 private:
  bool next(std::string_view& token) {
    while (pos_ < data_.size() && is_space(data_[pos_])) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) return false;
    const std::size_t end = std::min(data_.find_first_of(" \t\r\n", pos_), data_.size());
    token = data_.substr(pos_, end - pos_);
    pos_ = end;
    return true;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  std::string_view data_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

std::string number_text(double value) {
  std::string out;
  append_double(out, value);
  return out;
}

// The body of the file, element by element, in header order.
template <class Source>
class PlyBody {
 public:
  PlyBody(const PlyHeader& header, Source& source, const std::string& file)
      : header_(header), source_(source), file_(file) {}

  SoupRead run() {
    n_vertices_ = header_.elements[header_.vertex_element].count;
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      if (e == header_.vertex_element) {
        read_vertices(header_.elements[e]);
      } else if (e == header_.face_element) {
        read_faces(header_.elements[e]);
      } else {
        skip_element(header_.elements[e]);
      }
    }
    if (source_.has_trailing_data()) {
      throw IOError(file_, source_.position(), "unexpected data after the last element");
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const PlyElement& e, std::uint64_t item, const std::string& what) const {
    const std::string name = e.name + " " + std::to_string(item);
    const std::string where = source_.line_where();
    if (where.empty()) throw IOError(file_, name, what);
    throw IOError(file_, where, name + ": " + what);
  }

  double value(const PlyElement& e, std::uint64_t item, const PlyProperty& p, PlyScalar type) {
    double out = 0;
    switch (source_.read(type, out)) {
      case PlyRead::Ok: return out;
      case PlyRead::End:
        fail(e, item, "file ends inside this element (property '" + p.name + "'; truncated?)");
      case PlyRead::Bad: break;
    }
    fail(e, item, "property '" + p.name + "' is not a valid " + scalar_name(type));
  }

  // A list's length, checked against the bytes left before anything is read or kept.
  std::uint64_t list_count(const PlyElement& e, std::uint64_t item, const PlyProperty& p) {
    const double count = value(e, item, p, p.count_type);
    if (count < 0) fail(e, item, "list '" + p.name + "' has a negative length");
    const auto n = static_cast<std::uint64_t>(count);
    if (!source_.can_hold(n, p.type)) {
      fail(e, item,
           "list '" + p.name + "' announces " + std::to_string(n) +
               " values, more than the file holds (truncated?)");
    }
    return n;
  }

  void skip_property(const PlyElement& e, std::uint64_t item, const PlyProperty& p) {
    const std::uint64_t n = p.is_list ? list_count(e, item, p) : 1;
    for (std::uint64_t k = 0; k < n; ++k) value(e, item, p, p.type);
  }

  void skip_element(const PlyElement& e) {
    if (e.properties.empty()) return;  // nothing to read, however large the count
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) skip_property(e, i, p);
    }
  }

  void read_vertices(const PlyElement& e) {
    out_.soup.positions.reserve(e.count);  // the header check bounded count by the file size
    for (std::uint64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        const int axis = k == header_.xyz[0]   ? 0
                         : k == header_.xyz[1] ? 1
                         : k == header_.xyz[2] ? 2
                                               : -1;
        if (axis < 0) {
          skip_property(e, i, p);
          continue;
        }
        xyz[axis] = value(e, i, p, p.type);
        if (!std::isfinite(xyz[axis])) {
          fail(e, i, "coordinate is not finite (" + p.name + " = " + number_text(xyz[axis]) + ")");
        }
      }
      out_.soup.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }

  void read_corners(const PlyElement& e, std::uint64_t item, const PlyProperty& p) {
    const std::uint64_t n = list_count(e, item, p);
    if (n < 3) fail(e, item, "has " + count_of(n, "corner") + " (at least 3 needed)");
    corners_.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
      const double v = value(e, item, p, p.type);
      if (v != std::floor(v))
        fail(e, item, "vertex index " + number_text(v) + " is not an integer");
      if (!(v >= 0 && v < static_cast<double>(n_vertices_))) {
        fail(e, item,
             "vertex index " + number_text(v) + " is out of range (the file has " +
                 std::to_string(n_vertices_) + " vertices)");
      }
      corners_.push_back(static_cast<Index>(v));
    }
    out_.soup.add_face(corners_);
  }

  void read_faces(const PlyElement& e) {
    out_.soup.face_begin.reserve(e.count + 1);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        if (k == header_.index_list) {
          read_corners(e, i, e.properties[k]);
        } else {
          skip_property(e, i, e.properties[k]);
        }
      }
    }
  }

  const PlyHeader& header_;
  Source& source_;
  const std::string& file_;
  std::uint64_t n_vertices_ = 0;
  std::vector<Index> corners_;
  SoupRead out_;
};

void append_binary(std::string& out, const void* value, std::size_t size) {
  unsigned char bytes[8];
  std::memcpy(bytes, value, size);
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + size);
  out.append(reinterpret_cast<const char*>(bytes), size);
}

std::string ply_header(const WriteSource& source, bool is_binary, bool is_wide_count) {
  // int indices where they fit: every PLY reader knows them; Index is unsigned otherwise.
  const std::string index_type = source.n_vertices() <= INT_MAX ? "int" : "uint";
  std::string out = "ply\nformat ";
  out += is_binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment written by DGP Lab\nelement vertex ";
  append_uint(out, source.n_vertices());
  out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_uint(out, source.n_faces());
  out += is_wide_count ? "\nproperty list uint " : "\nproperty list uchar ";
  out += index_type + " vertex_indices\nend_header\n";
  return out;
}

}  // namespace

SoupRead read_ply(std::string_view data, const std::string& file, bool is_exact) {
  const PlyHeader header = parse_ply_header(data, file);
  if (SoupRead fast; !is_exact && fast_read_ply_binary(header, data, fast.soup)) return fast;
  const std::string_view body = data.substr(header.body_begin);
  if (header.encoding == PlyEncoding::Ascii) {
    AsciiSource source(body, header.body_line);
    return PlyBody<AsciiSource>(header, source, file).run();
  }
  BinarySource source(body, header.body_begin, header.encoding == PlyEncoding::BinaryBigEndian);
  return PlyBody<BinarySource>(header, source, file).run();
}

void write_ply(const WriteSource& source, bool is_binary, OutSink& sink) {
  const bool is_wide_count = source.max_degree() > UCHAR_MAX;
  std::string& out = sink.text();
  out += ply_header(source, is_binary, is_wide_count);
  source.for_each_position([&](const glm::dvec3& p) {
    if (is_binary) {
      for (int axis = 0; axis < 3; ++axis) append_binary(out, &p[axis], sizeof(double));
    } else {
      append_position_line(out, p);
    }
    sink.flush_if_full();
  });
  source.for_each_face([&](std::span<const Index> face) {
    const auto degree = static_cast<std::uint32_t>(face.size());
    const auto narrow = static_cast<std::uint8_t>(degree);
    if (is_binary) {
      append_binary(out, is_wide_count ? static_cast<const void*>(&degree) : &narrow,
                    is_wide_count ? 4 : 1);
      for (const Index v : face) append_binary(out, &v, sizeof v);
    } else {
      append_counted_face_line(out, face);
    }
    sink.flush_if_full();
  });
}

}  // namespace dgp::detail
