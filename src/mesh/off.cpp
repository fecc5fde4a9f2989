// Object File Format, ASCII: an optional "OFF" keyword (COFF, NOFF, STOFF... accepted; the
// extra per-vertex numbers are skipped), the counts "nv nf [ne]" on the keyword line or the
// next one, nv vertex lines "x y z ...", and nf face lines "n i0 ... i(n-1) [colour]".
// '#' starts a comment anywhere. One element per line, as every writer does.

#include <cstdint>
#include <string>

#include "mesh/big_array.h"
#include "mesh/errors.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

constexpr std::uint64_t kMaxCount = kErased - 1;  // element indices must fit Index
constexpr std::uint64_t kMinVertexBytes = 6;      // "0 0 0\n"
constexpr std::uint64_t kMinFaceBytes = 8;        // "3 0 1 2\n"

// [ST][C][N][4][n]OFF; sets is_higher_dim for 4OFF / nOFF, which we cannot read.
bool is_off_keyword(std::string_view k, bool& is_higher_dim) {
  if (k.starts_with("ST")) k.remove_prefix(2);
  for (const char flag : {'C', 'N', '4', 'n'}) {
    if (!k.empty() && k.front() == flag) {
      is_higher_dim = is_higher_dim || flag == '4' || flag == 'n';
      k.remove_prefix(1);
    }
  }
  return k == "OFF";
}

class OffReader {
 public:
  OffReader(std::string_view text, const std::string& file)
      : text_(text), cursor_(text), file_(file) {}

  SoupRead run(bool is_exact) {
    read_header();
    const std::string_view body = text_.substr(text_.size() - cursor_.remaining());
    if (!is_exact && fast_read_off_body(body, n_vertices_, n_faces_, out_.soup))
      return std::move(out_);
    // Only the exact reader keeps lines. (Reserving them for the fast path too and freeing
    // them unused would raise malloc's mmap threshold and keep the builder's arrays resident.)
    out_.face_lines.reserve(n_faces_);
    for (std::uint64_t v = 0; v < n_vertices_; ++v) read_vertex(v);
    for (std::uint64_t f = 0; f < n_faces_; ++f) read_face(f);
    if (next_content()) fail("unexpected content after the last face");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IOError(file_, "line " + std::to_string(cursor_.line_number()), what);
  }

  // The next line with content, comment removed, split into tokens_; false at the end.
  bool next_content() {
    std::string_view line;
    while (cursor_.next(line)) {
      if (const std::string bad = find_control_byte(line); !bad.empty()) {
        fail("unexpected byte " + bad + " (binary data in a text file?)");
      }
      line = line.substr(0, line.find('#'));
      tokens_ = split_tokens(line);
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  void read_header() {
    if (!next_content()) throw IOError(file_, "header", "no header (only comments or blank lines)");
    bool is_higher_dim = false;
    if (is_off_keyword(tokens_.front(), is_higher_dim)) {
      if (is_higher_dim) fail("4D and nD OFF files are not supported");
      if (tokens_.size() > 1 && tokens_[1] == "BINARY") fail("binary OFF is not supported");
      tokens_.erase(tokens_.begin());
      if (tokens_.empty() && !next_content()) {
        throw IOError(file_, "header", "the counts line 'vertices faces edges' is missing");
      }
    }
    read_counts();
  }

  void read_counts() {
    std::uint64_t counts[3] = {0, 0, 0};
    const std::string expected = "expected 'OFF' or the counts 'vertices faces edges', found ";
    if (tokens_.size() < 2 || tokens_.size() > 3) fail(expected + quote(tokens_.front()));
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (!parse_uint(tokens_[i], counts[i])) fail(expected + quote(tokens_[i]));
    }
    n_vertices_ = counts[0];
    n_faces_ = counts[1];
    // Never trust a count the file cannot hold: check it before reserving anything.
    const std::uint64_t room = cursor_.remaining() + 1;  // the last newline may be missing
    if (n_vertices_ > kMaxCount || n_faces_ > kMaxCount ||
        n_vertices_ * kMinVertexBytes + n_faces_ * kMinFaceBytes > room) {
      fail("counts announce " + std::to_string(n_vertices_) + " vertices and " +
           std::to_string(n_faces_) + " faces, more than the remaining " +
           std::to_string(cursor_.remaining()) + " bytes can hold (truncated file?)");
    }
    reserve_huge(out_.soup.positions, n_vertices_);
    reserve_huge(out_.soup.face_begin, n_faces_ + 1);
  }

  void read_vertex(std::uint64_t v) {
    const std::string name = "vertex " + std::to_string(v);
    if (!next_content()) {
      throw IOError(file_, name,
                    "file ends before this vertex (the header announces " +
                        std::to_string(n_vertices_) + "; truncated?)");
    }
    if (tokens_.size() < 3) fail(name + ": expected 'x y z'");
    glm::dvec3 xyz(0.0);
    if (const std::string error = parse_position(tokens_, name, xyz); !error.empty()) fail(error);
    out_.soup.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  void read_face(std::uint64_t f) {
    const std::string name = "face " + std::to_string(f);
    if (!next_content()) {
      throw IOError(file_, name,
                    "file ends before this face (the header announces " + std::to_string(n_faces_) +
                        "; truncated?)");
    }
    std::uint64_t degree = 0;
    if (!parse_uint(tokens_[0], degree))
      fail(name + ": corner count " + quote(tokens_[0]) + " is not an integer");
    if (degree < 3) fail(name + ": has " + count_of(degree, "corner") + " (at least 3 needed)");
    if (degree > tokens_.size() - 1) {
      fail(name + ": announces " + count_of(degree, "corner") + " but lists " +
           std::to_string(tokens_.size() - 1));
    }
    corners_.clear();
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
      std::uint64_t index = 0;
      double value = 0;
      if (i > degree) {  // a trailing colour
        if (parse_double(tokens_[i], value) == NumberParse::NotANumber) {
          fail(name + ": " + quote(tokens_[i]) + " is not a number");
        }
      } else if (!parse_uint(tokens_[i], index)) {
        fail(name + ": " + quote(tokens_[i]) + " is not a vertex index");
      } else if (index >= n_vertices_) {
        fail(name + ": vertex index " + std::to_string(index) + " is out of range (the file has " +
             std::to_string(n_vertices_) + " vertices)");
      } else {
        corners_.push_back(static_cast<Index>(index));
      }
    }
    out_.soup.add_face(corners_);
    out_.face_lines.push_back(cursor_.line_number());
  }

  std::string_view text_;
  LineCursor cursor_;
  const std::string& file_;
  std::vector<std::string_view> tokens_;
  std::vector<Index> corners_;
  std::uint64_t n_vertices_ = 0;
  std::uint64_t n_faces_ = 0;
  SoupRead out_;
};

}  // namespace

SoupRead read_off(std::string_view text, const std::string& file, bool is_exact) {
  return OffReader(skip_bom(text), file).run(is_exact);
}

void write_off(const WriteSource& source, OutSink& sink) {
  std::string& out = sink.text();
  out += "OFF\n";
  append_uint(out, source.n_vertices());
  out += ' ';
  append_uint(out, source.n_faces());
  out += " 0\n";
  source.for_each_position([&](const glm::dvec3& p) {
    append_position_line(out, p);
    sink.flush_if_full();
  });
  source.for_each_face([&](std::span<const Index> face) {
    append_counted_face_line(out, face);
    sink.flush_if_full();
  });
}

}  // namespace dgp::detail
