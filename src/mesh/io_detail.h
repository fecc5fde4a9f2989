#pragma once
// Private to the io module: the per-format readers and writers behind io.h, and the small
// text-scanning helpers they share. Not installed, not part of the API.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"
#include "mesh/soup.h"

namespace dgp::detail {

// What a reader returns: the soup, plus the line of each face where the format has lines
// (empty for binary PLY), so read_mesh can point a builder problem at its line.
struct SoupRead {
  PolygonSoup soup;
  std::vector<std::size_t> face_lines;
};

// Each reader parses a whole file already in memory; `file` is only used in messages.
// It tries its fast path first (no face lines) unless `is_exact`, then the exact reader.
// \throw IOError(file, where, what) on the first problem [O(size)].
SoupRead read_obj(std::string_view text, const std::string& file, bool is_exact = false);
SoupRead read_off(std::string_view text, const std::string& file, bool is_exact = false);
SoupRead read_ply(std::string_view data, const std::string& file, bool is_exact = false);

// ---- fast paths (io_fast.cpp) ----
// Each fills `soup` from a well-formed file and returns true, or leaves it empty and
// returns false at the first thing it does not expect (the exact reader then reads the
// file and names the problem). They allocate only what the counts bound by the size allow.

// The OFF body after the counts line, which announced n_vertices and n_faces.
bool fast_read_off_body(std::string_view body, std::uint64_t n_vertices, std::uint64_t n_faces,
                        PolygonSoup& soup);
// OBJ with "v", plain-index "f", "vt", "vn", comments and group/material names only.
bool fast_read_obj(std::string_view text, PolygonSoup& soup);

// Where a writer puts the file's bytes: it appends to text() and calls flush_if_full()
// after each element, so the file goes out in chunks of about a megabyte instead of being
// built whole in memory. A failed write is kept (ok(), error()) and later bytes dropped.
class OutSink {
 public:
  explicit OutSink(std::FILE* file) : file_(file) { buffer_.reserve(kChunk + kChunk / 4); }
  std::string& text() { return buffer_; }
  void flush_if_full() {
    if (buffer_.size() >= kChunk) flush();
  }
  void flush();
  bool ok() const { return error_ == 0; }
  int error() const { return error_; }

 private:
  static constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::FILE* file_;
  std::string buffer_;
  int error_ = 0;
};

// What a writer writes, in file order: the positions, then each face as its position
// indices. Either a soup as it is, or a mesh read in place with to_soup's numbering (live
// vertices numbered densely in index order, each live face from its halfedge), so that
// writing a mesh needs no copy of it.
class WriteSource {
 public:
  // \throw InvalidInput for a soup whose file would not read back (an index out of range,
  // a face of fewer than 3 corners, a non-finite position) [O(size)].
  explicit WriteSource(const PolygonSoup& soup);
  // \throw TopologyError for a broken face cycle, InvalidInput for a face of fewer than 3
  // corners or a non-finite position [O(V + H)]. Nothing is written before these checks.
  explicit WriteSource(const Mesh& mesh);

  std::size_t n_vertices() const { return n_vertices_; }
  std::size_t n_faces() const { return n_faces_; }
  std::size_t max_degree() const { return max_degree_; }

  // f(const glm::dvec3&) for each vertex in file order.
  template <class F>
  void for_each_position(F&& f) const;
  // f(std::span<const Index>) for each face in file order; the span lives for the call.
  template <class F>
  void for_each_face(F&& f) const;

 private:
  Index file_index(Index v) const { return vertex_map_.empty() ? v : vertex_map_[v]; }

  const PolygonSoup* soup_ = nullptr;
  const Mesh* mesh_ = nullptr;
  std::vector<Index> vertex_map_;  // mesh vertex -> file index; empty when none is erased
  std::size_t n_vertices_ = 0;
  std::size_t n_faces_ = 0;
  std::size_t max_degree_ = 0;
};

template <class F>
void WriteSource::for_each_position(F&& f) const {
  if (soup_ != nullptr) {
    for (const glm::dvec3& p : soup_->positions) f(p);
    return;
  }
  const auto n = static_cast<Index>(mesh_->vertex_slots());
  for (Index v = 0; v < n; ++v)
    if (!mesh_->is_erased(ElementKind::Vertex, v)) f(mesh_->vertex_position(v));
}

template <class F>
void WriteSource::for_each_face(F&& f) const {
  if (soup_ != nullptr) {
    for (std::size_t i = 0; i < soup_->n_faces(); ++i) f(soup_->face(i));
    return;
  }
  std::vector<Index> corners;
  corners.reserve(max_degree_);
  const auto n = static_cast<Index>(mesh_->face_slots());
  for (Index face = 0; face < n; ++face) {
    if (mesh_->is_erased(ElementKind::Face, face)) continue;
    corners.clear();
    const Index start = mesh_->face_halfedge(face);
    Index h = start;
    do {  // the constructor checked that every cycle closes over live vertices
      const HalfedgeRecord& record = mesh_->halfedge_record(h);
      corners.push_back(file_index(record.vertex));
      h = record.next;
    } while (h != start);
    f(std::span<const Index>(corners));
  }
}

// Each writer writes the whole file from a checked source [O(size)].
void write_obj(const WriteSource& source, OutSink& sink);
void write_off(const WriteSource& source, OutSink& sink);
void write_ply(const WriteSource& source, bool is_binary, OutSink& sink);

// ---- PLY header (ply_header.cpp), used by the PLY body reader in ply.cpp ----

enum class PlyScalar : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyEncoding : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };
enum class PlyRead : std::uint8_t { Ok, End, Bad };  // a body read: value, end of data, garbage

struct PlyProperty {
  std::string name;
  PlyScalar type = PlyScalar::Float32;  // the value type (the item type of a list)
  bool is_list = false;
  PlyScalar count_type = PlyScalar::UInt8;  // lists only
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

inline constexpr std::size_t kNoPly = static_cast<std::size_t>(-1);

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t vertex_element = kNoPly;            // index into elements
  std::size_t face_element = kNoPly;              // kNoPly when the file has no faces
  std::size_t xyz[3] = {kNoPly, kNoPly, kNoPly};  // property indices in the vertex element
  std::size_t index_list = kNoPly;  // "vertex_indices" / "vertex_index" in the face element
  std::size_t body_begin = 0;       // byte offset of the first element
  std::size_t body_line = 0;        // its line number (ASCII)
};

// Parses and checks the header: known types, x/y/z and an index list present, and counts
// the remaining bytes can hold. \throw IOError(file, "header", "line N: ...") [O(header)].
PlyHeader parse_ply_header(std::string_view data, const std::string& file);

// Binary little-endian PLY whose only list is the face element's index list.
bool fast_read_ply_binary(const PlyHeader& header, std::string_view data, PolygonSoup& soup);

std::size_t scalar_size(PlyScalar type);  // bytes in binary encoding
const char* scalar_name(PlyScalar type);  // "uchar", "float", ...
bool is_integral(PlyScalar type);
bool fits(PlyScalar type, std::int64_t value);  // within the integral type's range
double decode_scalar(PlyScalar type, const unsigned char* bytes);  // native byte order

// ---- shared text helpers (io.cpp) ----

// Splits text into lines ending in "\n", "\r\n" or a lone "\r" (as tinyobjloader does, so
// line numbers agree with its messages). A final line without a newline still counts.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool next(std::string_view& line);                             // false at the end
  std::size_t line_number() const { return line_; }              // of the last line returned
  std::size_t remaining() const { return text_.size() - pos_; }  // bytes not yet returned

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

// Pops the next token separated by spaces or tabs from `rest`; false when none is left.
bool next_token(std::string_view& rest, std::string_view& token);

// All tokens of one line, separated by spaces or tabs.
std::vector<std::string_view> split_tokens(std::string_view line);

// A control byte (below 0x20 except tab, or 0x7f) in `line`, as "0x01", or "" if none.
// Text formats never contain one, so one means binary garbage.
std::string find_control_byte(std::string_view line);

enum class NumberParse { Ok, NotANumber, NotFinite };

// Parses the whole token as a double, correctly rounded (std::from_chars); accepts a
// leading '+'. NaN, infinity and overflow give NotFinite (out is then NaN or +-inf);
// underflow gives +-0.
NumberParse parse_double(std::string_view token, double& out);

// Parses the first three tokens as a finite position into `out` and checks that the rest
// are numbers. Returns "" or the message for `element` ("vertex 3: ... is not a number").
std::string parse_position(const std::vector<std::string_view>& tokens, const std::string& element,
                           glm::dvec3& out);

// Parses the whole token as a decimal integer (optional sign); false on garbage/overflow.
bool parse_int(std::string_view token, std::int64_t& out);
bool parse_uint(std::string_view token, std::uint64_t& out);

// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars).
void append_double(std::string& out, double value);
void append_uint(std::string& out, std::uint64_t value);
// The text writers' lines: "x y z\n" (exact decimals), and "n v0 v1 ...\n" for a face
// as OFF and ASCII PLY write it.
void append_position_line(std::string& out, const glm::dvec3& p);
void append_counted_face_line(std::string& out, std::span<const Index> face);

// "1 corner", "3 corners": a count with its noun, for messages.
std::string count_of(std::uint64_t n, const char* noun);

// "'tok'" shortened to a printable, bounded form for messages.
std::string quote(std::string_view token);

// Skips a UTF-8 byte order mark, which some editors put at the start of text files.
std::string_view skip_bom(std::string_view text);

}  // namespace dgp::detail
