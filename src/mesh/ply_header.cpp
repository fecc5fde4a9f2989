// The PLY header: "ply", "format ...", then element and property declarations up to
// "end_header". Its counts are checked against the bytes that follow, so a header that
// announces 10^12 vertices in a small file is refused before anything is allocated.

#include <cstring>
#include <string>

#include "mesh/errors.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

struct ScalarName {
  std::string_view name;
  PlyScalar type;
};

constexpr ScalarName kScalarNames[] = {
    {"char", PlyScalar::Int8},      {"int8", PlyScalar::Int8},       {"uchar", PlyScalar::UInt8},
    {"uint8", PlyScalar::UInt8},    {"short", PlyScalar::Int16},     {"int16", PlyScalar::Int16},
    {"ushort", PlyScalar::UInt16},  {"uint16", PlyScalar::UInt16},   {"int", PlyScalar::Int32},
    {"int32", PlyScalar::Int32},    {"uint", PlyScalar::UInt32},     {"uint32", PlyScalar::UInt32},
    {"float", PlyScalar::Float32},  {"float32", PlyScalar::Float32}, {"double", PlyScalar::Float64},
    {"float64", PlyScalar::Float64}};

constexpr std::uint64_t kMaxCount = kErased - 1;  // vertex and face indices must fit Index

class HeaderParser {
 public:
  HeaderParser(std::string_view data, const std::string& file) : data_(data), file_(file) {}

  PlyHeader run() {
    std::string_view line;
    if (!data_.starts_with("ply") || !next_line(line) || line != "ply") {
      throw IOError(file_, "header", "not a PLY file (the first line must be 'ply')");
    }
    bool is_done = false;
    while (!is_done) {
      if (!next_line(line)) {
        throw IOError(file_, "header", "no 'end_header' line (truncated file?)");
      }
      is_done = parse_line(line);
    }
    if (!has_format_) throw IOError(file_, "header", "no 'format' line");
    header_.body_begin = pos_;
    header_.body_line = line_ + 1;
    check_sizes();
    check_structure();
    return std::move(header_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IOError(file_, "header", "line " + std::to_string(line_) + ": " + what);
  }

  // Header lines end in '\n' (a '\r' before it is dropped). A lone '\r' is not a line end
  // here: binary data follows the header and may start with any byte.
  bool next_line(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = std::min(data_.find('\n', pos_), data_.size());
    line = data_.substr(pos_, end - pos_);
    if (line.ends_with('\r')) line.remove_suffix(1);
    pos_ = std::min(end + 1, data_.size());
    ++line_;
    if (const std::string bad = find_control_byte(line); !bad.empty()) {
      fail("unexpected byte " + bad + " in the header");
    }
    return true;
  }

  // Returns true at "end_header".
  bool parse_line(std::string_view line) {
    const std::vector<std::string_view> t = split_tokens(line);
    if (t.empty()) return false;
    if (t[0] == "end_header") return true;
    if (t[0] == "comment" || t[0] == "obj_info") return false;
    if (t[0] == "format") {
      parse_format(t);
    } else if (t[0] == "element") {
      parse_element(t);
    } else if (t[0] == "property") {
      parse_property(t);
    } else {
      fail("unknown header keyword " + quote(t[0]));
    }
    return false;
  }

  void parse_format(const std::vector<std::string_view>& t) {
    if (has_format_) fail("second 'format' line");
    if (t.size() != 3) fail("expected 'format <encoding> 1.0'");
    if (t[1] == "ascii") {
      header_.encoding = PlyEncoding::Ascii;
    } else if (t[1] == "binary_little_endian") {
      header_.encoding = PlyEncoding::BinaryLittleEndian;
    } else if (t[1] == "binary_big_endian") {
      header_.encoding = PlyEncoding::BinaryBigEndian;
    } else {
      fail("unknown encoding " + quote(t[1]));
    }
    if (t[2] != "1.0") fail("unsupported PLY version " + quote(t[2]) + " (expected 1.0)");
    has_format_ = true;
  }

  void parse_element(const std::vector<std::string_view>& t) {
    PlyElement element;
    if (t.size() != 3 || !parse_uint(t[2], element.count))
      fail("expected 'element <name> <count>'");
    element.name = std::string(t[1]);
    for (const PlyElement& e : header_.elements) {
      if (e.name == element.name) fail("second element " + quote(t[1]));
    }
    header_.elements.push_back(std::move(element));
  }

  PlyScalar scalar(std::string_view name) const {
    for (const ScalarName& s : kScalarNames) {
      if (s.name == name) return s.type;
    }
    fail("unknown property type " + quote(name));
  }

  void parse_property(const std::vector<std::string_view>& t) {
    if (header_.elements.empty()) fail("property before any element");
    PlyProperty p;
    if (t.size() >= 2 && t[1] == "list") {
      if (t.size() != 5) fail("expected 'property list <count type> <value type> <name>'");
      p.is_list = true;
      p.count_type = scalar(t[2]);
      p.type = scalar(t[3]);
      if (!is_integral(p.count_type))
        fail("list count type " + quote(t[2]) + " is not an integer type");
    } else {
      if (t.size() != 3) fail("expected 'property <type> <name>'");
      p.type = scalar(t[1]);
    }
    p.name = std::string(t.back());
    PlyElement& element = header_.elements.back();
    for (const PlyProperty& q : element.properties) {
      if (q.name == p.name)
        fail("second property " + quote(p.name) + " in element " + quote(element.name));
    }
    element.properties.push_back(std::move(p));
  }

  std::size_t find_property(const PlyElement& e, std::string_view name) const {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      if (e.properties[k].name == name) return k;
    }
    return kNoPly;
  }

  void check_structure() {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      if (header_.elements[e].name == "vertex") header_.vertex_element = e;
      if (header_.elements[e].name == "face") header_.face_element = e;
    }
    if (header_.vertex_element == kNoPly) throw IOError(file_, "header", "no 'vertex' element");
    const PlyElement& vertex = header_.elements[header_.vertex_element];
    for (int axis = 0; axis < 3; ++axis) {
      const char name[2] = {static_cast<char>('x' + axis), '\0'};
      header_.xyz[axis] = find_property(vertex, name);
      if (header_.xyz[axis] == kNoPly || vertex.properties[header_.xyz[axis]].is_list) {
        throw IOError(file_, "header",
                      std::string("the vertex element has no scalar property '") + name + "'");
      }
    }
    if (vertex.count > kMaxCount) throw IOError(file_, "header", "too many vertices");
    if (header_.face_element == kNoPly) return;
    const PlyElement& face = header_.elements[header_.face_element];
    header_.index_list = find_property(face, "vertex_indices");
    if (header_.index_list == kNoPly) header_.index_list = find_property(face, "vertex_index");
    if (header_.index_list == kNoPly || !face.properties[header_.index_list].is_list) {
      throw IOError(file_, "header",
                    "the face element has no list property 'vertex_indices' (or 'vertex_index')");
    }
    if (face.count > kMaxCount) throw IOError(file_, "header", "too many faces");
  }

  // Smallest encoding of one item: binary, the scalars plus list counts; ASCII, one digit
  // and one separator per property.
  std::uint64_t min_item_bytes(const PlyElement& e) const {
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : e.properties) {
      if (header_.encoding == PlyEncoding::Ascii) {
        bytes += 2;
      } else {
        bytes += scalar_size(p.is_list ? p.count_type : p.type);
      }
    }
    return bytes;
  }

  void check_sizes() const {
    const std::uint64_t room =
        data_.size() - header_.body_begin + 1;  // the last newline may be missing
    std::uint64_t total = 0;
    for (const PlyElement& e : header_.elements) {
      const std::uint64_t m = min_item_bytes(e);
      if (m == 0) continue;
      if (e.count > room / m || (total += e.count * m) > room) {
        throw IOError(file_, "header",
                      "element " + quote(e.name) + " announces " + std::to_string(e.count) +
                          " items, more than the " + std::to_string(room - 1) +
                          " bytes after the header can hold (truncated file?)");
      }
    }
  }

  std::string_view data_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  bool has_format_ = false;
  PlyHeader header_;
};

template <class T>
double load(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return static_cast<double>(value);
}

}  // namespace

PlyHeader parse_ply_header(std::string_view data, const std::string& file) {
  return HeaderParser(data, file).run();
}

std::size_t scalar_size(PlyScalar type) {
  switch (type) {
    case PlyScalar::Int8:
    case PlyScalar::UInt8: return 1;
    case PlyScalar::Int16:
    case PlyScalar::UInt16: return 2;
    case PlyScalar::Int32:
    case PlyScalar::UInt32:
    case PlyScalar::Float32: return 4;
    case PlyScalar::Float64: return 8;
  }
  return 8;
}

const char* scalar_name(PlyScalar type) {
  for (const ScalarName& s : kScalarNames) {
    if (s.type == type) return s.name.data();  // the names are literals, so terminated
  }
  return "?";
}

bool is_integral(PlyScalar type) {
  return type != PlyScalar::Float32 && type != PlyScalar::Float64;
}

bool fits(PlyScalar type, std::int64_t value) {
  switch (type) {
    case PlyScalar::Int8: return value >= INT8_MIN && value <= INT8_MAX;
    case PlyScalar::UInt8: return value >= 0 && value <= UINT8_MAX;
    case PlyScalar::Int16: return value >= INT16_MIN && value <= INT16_MAX;
    case PlyScalar::UInt16: return value >= 0 && value <= UINT16_MAX;
    case PlyScalar::Int32: return value >= INT32_MIN && value <= INT32_MAX;
    case PlyScalar::UInt32: return value >= 0 && value <= UINT32_MAX;
    case PlyScalar::Float32:
    case PlyScalar::Float64: return true;
  }
  return false;
}

double decode_scalar(PlyScalar type, const unsigned char* bytes) {
  switch (type) {
    case PlyScalar::Int8: return load<std::int8_t>(bytes);
    case PlyScalar::UInt8: return load<std::uint8_t>(bytes);
    case PlyScalar::Int16: return load<std::int16_t>(bytes);
    case PlyScalar::UInt16: return load<std::uint16_t>(bytes);
    case PlyScalar::Int32: return load<std::int32_t>(bytes);
    case PlyScalar::UInt32: return load<std::uint32_t>(bytes);
    case PlyScalar::Float32: return load<float>(bytes);
    case PlyScalar::Float64: return load<double>(bytes);
  }
  return 0;
}

}  // namespace dgp::detail
