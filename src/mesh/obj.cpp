// Wavefront OBJ. tinyobjloader does the structural parse (polygons, v/vt/vn corners,
// negative indices, groups). It is lenient in ways a course framework cannot be: it turns
// garbage, "nan" and "inf" into 0 silently, skips unknown lines, drops faces of fewer than
// 3 corners, only warns about out-of-range indices (negative ones reach us as negative
// numbers) and its float parser is not correctly rounded (0.30000000000000004 reads back as
// 0.3000000000000001). So a strict pre-scan of our own checks every line first, keeps the
// positions it parses with std::from_chars (exact), and records each face's line and corner
// count (tinyobjloader stores counts in an unsigned char: a 300-gon comes back as a 44-gon).
// This is the exact reader: common files are read by the fast path (io_fast.cpp), which
// needs neither, and come here only when it gives up.

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include <climits>
#include <tiny_obj_loader.h>

#include "mesh/errors.h"
#include "mesh/io_detail.h"

namespace dgp::detail {
namespace {

// Statements of the OBJ specification that carry nothing a polygon soup keeps. Anything
// else (including tinyobjloader's own "t" and "vw" extensions) is reported as garbage.
constexpr std::array<std::string_view, 37> kIgnoredStatements = {
    "vt",    "vn",     "vp",       "g",        "o",    "s",          "usemtl",    "mtllib",
    "l",     "p",      "cstype",   "deg",      "bmat", "step",       "curv",      "curv2",
    "surf",  "parm",   "trim",     "hole",     "scrv", "sp",         "end",       "con",
    "mg",    "bevel",  "c_interp", "d_interp", "lod",  "shadow_obj", "trace_obj", "ctech",
    "stech", "maplib", "usemap",   "call",     "csh"};

constexpr std::int64_t kMaxObjIndex = INT_MAX;  // tinyobjloader stores indices as int

struct ObjScan {
  std::vector<glm::dvec3> positions;
  std::vector<std::size_t> face_lines;
  std::vector<std::size_t> face_degrees;
  std::vector<std::int64_t> face_max_index;  // largest positive (1-based) index per face
};

class ObjScanner {
 public:
  ObjScanner(std::string_view text, const std::string& file) : cursor_(text), file_(file) {}

  // One pass over every line. \throw IOError naming the line.
  ObjScan run() {
    std::string_view line;
    while (cursor_.next(line)) scan_line(line);
    check_forward_indices();
    return std::move(scan_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IOError(file_, "line " + std::to_string(cursor_.line_number()), what);
  }
  [[noreturn]] void fail_face(const std::string& what) const {
    fail("face " + std::to_string(scan_.face_lines.size()) + ": " + what);
  }

  void scan_line(std::string_view line) {
    if (const std::string bad = find_control_byte(line); !bad.empty()) {
      fail("unexpected byte " + bad + " (binary data in a text file?)");
    }
    std::string_view keyword;
    if (!next_token(line, keyword) || keyword.front() == '#') return;
    if (keyword == "v") return scan_vertex(line);
    if (keyword == "f") return scan_face(line);
    if (keyword == "vt" || keyword == "vn" || keyword == "vp") return scan_numbers(keyword, line);
    if (std::find(kIgnoredStatements.begin(), kIgnoredStatements.end(), keyword) ==
        kIgnoredStatements.end()) {
      fail("unknown statement " + quote(keyword));
    }
  }

  void scan_vertex(std::string_view rest) {
    const std::vector<std::string_view> tokens = split_tokens(rest);
    const std::string name = "vertex " + std::to_string(scan_.positions.size());
    if (tokens.size() < 3 || tokens.size() > 7) {
      fail(name + ": expected 'v x y z' (found " + count_of(tokens.size(), "number") + ")");
    }
    glm::dvec3 xyz(0.0);
    if (const std::string error = parse_position(tokens, name, xyz); !error.empty()) fail(error);
    if (scan_.positions.size() >= static_cast<std::size_t>(kMaxObjIndex)) fail("too many vertices");
    scan_.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  void scan_numbers(std::string_view keyword, std::string_view rest) {
    std::string_view token;
    while (next_token(rest, token)) {
      double value = 0;
      if (parse_double(token, value) == NumberParse::NotANumber) {
        fail(quote(keyword) + " line: " + quote(token) + " is not a number");
      }
    }
  }

  // "v", "v/vt", "v//vn" or "v/vt/vn"; returns v (1-based, or negative = relative).
  std::int64_t parse_corner(std::string_view token) const {
    std::string_view parts[3];
    std::size_t n_parts = 0;
    for (std::size_t start = 0;;) {
      const std::size_t slash = std::min(token.find('/', start), token.size());
      if (n_parts == 3) fail_face("corner " + quote(token) + " has too many '/'");
      parts[n_parts++] = token.substr(start, slash - start);
      if (slash == token.size()) break;
      start = slash + 1;
    }
    std::int64_t v = 0;
    for (std::size_t i = 0; i < n_parts; ++i) {
      if (parts[i].empty() && i == 1 && n_parts == 3) continue;  // "v//vn"
      std::int64_t value = 0;
      if (!parse_int(parts[i], value) || value == 0 || value > kMaxObjIndex ||
          value < -kMaxObjIndex) {
        fail_face("corner " + quote(token) + " is not a valid index (indices start at 1)");
      }
      if (i == 0) v = value;
    }
    return v;
  }

  void scan_face(std::string_view rest) {
    std::string_view token;
    std::size_t degree = 0;
    std::int64_t max_index = 0;
    const auto n_before = static_cast<std::int64_t>(scan_.positions.size());
    while (next_token(rest, token)) {
      const std::int64_t v = parse_corner(token);
      if (v < 0 && -v > n_before) {
        fail_face("relative index " + std::to_string(v) + " reaches before the first vertex (" +
                  std::to_string(n_before) + " vertices so far)");
      }
      max_index = std::max(max_index, v);
      ++degree;
    }
    if (degree < 3) {
      fail_face("has " + count_of(degree, "corner") + " (at least 3 needed)");
    }
    scan_.face_lines.push_back(cursor_.line_number());
    scan_.face_degrees.push_back(degree);
    scan_.face_max_index.push_back(max_index);
  }

  // Positive indices may name vertices defined later, so they are checked at the end.
  void check_forward_indices() const {
    const auto n = static_cast<std::int64_t>(scan_.positions.size());
    for (std::size_t f = 0; f < scan_.face_max_index.size(); ++f) {
      if (scan_.face_max_index[f] > n) {
        throw IOError(file_, "line " + std::to_string(scan_.face_lines[f]),
                      "face " + std::to_string(f) + ": vertex index " +
                          std::to_string(scan_.face_max_index[f]) +
                          " is out of range (the file has " + std::to_string(n) + " vertices)");
      }
    }
  }

  LineCursor cursor_;
  const std::string& file_;
  ObjScan scan_;
};

// tinyobjloader reports "... line 12.)"; keep its number for our location.
std::string line_of(const std::string& message) {
  const std::size_t at = message.rfind("line ");
  if (at == std::string::npos) return "";
  std::size_t end = at + 5;
  while (end < message.size() && message[end] >= '0' && message[end] <= '9') ++end;
  return end > at + 5 ? message.substr(at, end - at) : "";
}

// Every face's corners, concatenated in file order, and tinyobjloader's corner counts.
struct ObjCorners {
  std::size_t n_vertices = 0;
  std::vector<int> corners;
  std::vector<unsigned char> degrees;  // tinyobjloader keeps a face's count in a uchar
};

ObjCorners parse_faces(std::string_view text, const std::string& file) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // keep polygons as they are
  config.vertex_color = false;
  tinyobj::ObjReader reader;  // keeps warnings in reader.Warning(); it prints nothing
  if (!reader.ParseFromString(std::string(text), "", config)) {
    std::string what = reader.Error();
    what = what.substr(0, what.find('\n'));
    throw IOError(file, line_of(what), "tinyobjloader: " + (what.empty() ? "parse failed" : what));
  }
  ObjCorners out;
  out.n_vertices = reader.GetAttrib().vertices.size() / 3;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& i : shape.mesh.indices) out.corners.push_back(i.vertex_index);
    out.degrees.insert(out.degrees.end(), shape.mesh.num_face_vertices.begin(),
                       shape.mesh.num_face_vertices.end());
  }
  return out;
}

// The library and the pre-scan must agree face by face; they always should, and a
// disagreement is reported rather than trusted.
void check_agreement(const ObjScan& scan, const ObjCorners& parsed, const std::string& file) {
  std::size_t n_corners = 0;
  for (const std::size_t d : scan.face_degrees) n_corners += d;
  bool is_same = parsed.n_vertices == scan.positions.size() &&
                 parsed.degrees.size() == scan.face_degrees.size() &&
                 parsed.corners.size() == n_corners;
  for (std::size_t f = 0; is_same && f < parsed.degrees.size(); ++f) {
    is_same = parsed.degrees[f] == static_cast<unsigned char>(scan.face_degrees[f]);
  }
  if (!is_same) {
    throw IOError(file, "",
                  "tinyobjloader read " + count_of(parsed.n_vertices, "vertex") + ", " +
                      count_of(parsed.degrees.size(), "face") + " and " +
                      count_of(parsed.corners.size(), "corner") + ", the pre-scan " +
                      std::to_string(scan.positions.size()) + ", " +
                      std::to_string(scan.face_degrees.size()) + " and " +
                      std::to_string(n_corners));
  }
}

}  // namespace

SoupRead read_obj(std::string_view text, const std::string& file, bool is_exact) {
  text = skip_bom(text);
  if (SoupRead fast; !is_exact && fast_read_obj(text, fast.soup)) return fast;
  ObjScan scan = ObjScanner(text, file).run();
  const ObjCorners parsed = parse_faces(text, file);
  check_agreement(scan, parsed, file);
  SoupRead out;
  out.soup.positions = std::move(scan.positions);
  const auto n = static_cast<std::int64_t>(out.soup.positions.size());
  out.soup.corners.reserve(parsed.corners.size());
  out.soup.face_begin.reserve(scan.face_degrees.size() + 1);
  std::size_t c = 0;
  // Split by the pre-scan's counts: tinyobjloader's uchar count wraps above 255 corners.
  for (std::size_t f = 0; f < scan.face_degrees.size(); ++f) {
    for (const std::size_t end = c + scan.face_degrees[f]; c < end; ++c) {
      const int v = parsed.corners[c];
      if (v < 0 || v >= n) {  // cannot happen after the pre-scan; kept so it never crashes
        throw IOError(file, "line " + std::to_string(scan.face_lines[f]),
                      "face " + std::to_string(f) + ": vertex index out of range");
      }
      out.soup.corners.push_back(static_cast<Index>(v));
    }
    out.soup.face_begin.push_back(c);
  }
  out.face_lines = std::move(scan.face_lines);
  return out;
}

void write_obj(const WriteSource& source, OutSink& sink) {
  std::string& out = sink.text();
  out += "# written by DGP Lab\n";
  source.for_each_position([&](const glm::dvec3& p) {
    out += "v ";
    append_position_line(out, p);
    sink.flush_if_full();
  });
  source.for_each_face([&](std::span<const Index> face) {
    out += 'f';
    for (const Index v : face) {
      out += ' ';
      append_uint(out, std::uint64_t{v} + 1);
    }
    out += '\n';
    sink.flush_if_full();
  });
}

}  // namespace dgp::detail
