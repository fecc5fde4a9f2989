// Format dispatch and the checks every format shares: the file itself (missing, directory,
// permissions, empty) and turning a BuildError into an IOError (what a writer is handed is
// checked in io_write.cpp). The text-scanning helpers shared by the readers are at the end.

#include "mesh/io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <string_view>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "mesh/big_array.h"
#include "mesh/io_detail.h"

namespace dgp {
namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

std::string errno_text(int err) { return std::strerror(err); }

// Refuses what is not a regular file before opening it: a FIFO or a device would block
// or never end, and a directory "opens" on some systems.
void check_readable_path(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    throw IOError(path, "",
                  ec && ec != std::errc::no_such_file_or_directory
                      ? "cannot access file (" + ec.message() + ")"
                      : "no such file");
  }
  if (fs::is_directory(st)) throw IOError(path, "", "is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) throw IOError(path, "", "not a regular file");
}

// The whole file in one buffer of its size, filled by one read: mapped memory of its own
// rather than the heap, so that freeing it gives the pages back at once (a freed heap block
// of tens of MB would also raise malloc's mmap threshold and keep later arrays resident).
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw IOError(path, "", "cannot open file (" + errno_text(errno) + ")");
    try {
      read_all(fd, path);
    } catch (...) {
      ::close(fd);
      release();
      throw;
    }
    ::close(fd);
    if (size_ == 0) {
      release();
      throw IOError(path, "", "file is empty");
    }
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes() { release(); }

  std::string_view view() const { return {data_, size_}; }

 private:
  // Reads up to the size fstat gives; a file that grows meanwhile gets a larger buffer.
  void read_all(int fd, const std::string& path) {
    struct stat st {};
    if (::fstat(fd, &st) != 0)
      throw IOError(path, "", "cannot stat file (" + errno_text(errno) + ")");
    std::size_t capacity = static_cast<std::size_t>(std::max<off_t>(st.st_size, 0)) + 1;
    for (;;) {
      reserve(capacity, path);
      while (size_ < capacity_) {
        const ssize_t got = ::read(fd, data_ + size_, capacity_ - size_);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw IOError(path, "", "read error (" + errno_text(errno) + ")");
        if (got == 0) return;
        size_ += static_cast<std::size_t>(got);
      }
      capacity = 2 * capacity_;
    }
  }
  void reserve(std::size_t capacity, const std::string& path) {
    const std::size_t wanted = capacity;
    capacity = detail::huge_mapping_bytes(capacity);
    void* fresh =
        ::mmap(nullptr, capacity, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (fresh == MAP_FAILED) throw IOError(path, "", "out of memory reading the file");
    detail::advise_huge_pages(fresh, wanted);
    if (size_ > 0) std::memcpy(fresh, data_, size_);
    release();
    data_ = static_cast<char*>(fresh);
    capacity_ = capacity;
  }
  void release() {
    if (data_ != nullptr) ::munmap(data_, capacity_);
    data_ = nullptr;
  }

  char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

// Opens the file, lets `write` fill it through a sink and closes it. \throw IOError.
template <class Write>
void store_file(const std::string& path, const Write& write) {
  FilePtr file(std::fopen(path.c_str(), "wb"));
  if (!file) throw IOError(path, "", "cannot open file for writing (" + errno_text(errno) + ")");
  detail::OutSink sink(file.get());
  write(sink);
  sink.flush();
  const bool is_closed = std::fclose(file.release()) == 0;
  if (!sink.ok() || !is_closed) {
    throw IOError(path, "", "write failed (" + errno_text(sink.ok() ? errno : sink.error()) + ")");
  }
}

// The source has been checked, so a file is only opened for what can be written whole.
void write_source(const detail::WriteSource& source, const std::string& path, MeshFormat format) {
  store_file(path, [&](detail::OutSink& sink) {
    switch (format) {
      case MeshFormat::Obj: return detail::write_obj(source, sink);
      case MeshFormat::Off: return detail::write_off(source, sink);
      case MeshFormat::PlyAscii: return detail::write_ply(source, false, sink);
      case MeshFormat::PlyBinary: return detail::write_ply(source, true, sink);
    }
  });
}

// The path is checked, then the extension, and only then is the file read.
// `is_exact` skips the fast paths, for the line of each face.
detail::SoupRead read_any(const std::string& path, bool is_exact = false) {
  check_readable_path(path);
  const MeshFormat format = format_from_path(path);
  const detail::MappedLargeBlocks mapped;  // before the file's buffer: it is freed first
  const FileBytes file(path);
  const std::string_view bytes = file.view();
  switch (format) {
    case MeshFormat::Obj: return detail::read_obj(bytes, path, is_exact);
    case MeshFormat::Off: return detail::read_off(bytes, path, is_exact);
    case MeshFormat::PlyAscii:
    case MeshFormat::PlyBinary: return detail::read_ply(bytes, path, is_exact);
  }
  throw IOError(path, "", "unknown mesh format");
}

// "face 12: edge (3, 4) ..." -> where "face 12", what "non-manifold edge: edge (3, 4) ...".
IOError to_io_error(const std::string& file, const BuildError& error,
                    const std::vector<std::size_t>& face_lines) {
  if (error.problems().empty()) return IOError(file, "", error.what());
  const BuildProblem& first = error.problems().front();
  std::string where;
  if (first.face != kNoIndex) {
    where = "face " + std::to_string(first.face);
  } else if (first.vertex != kNoIndex) {
    where = "vertex " + std::to_string(first.vertex);
  }
  std::string what = first.message;
  if (!where.empty() && what.starts_with(where + ": ")) what.erase(0, where.size() + 2);
  const std::string name = problem_name(first.kind);
  if (what.find(name) == std::string::npos) what = name + ": " + what;
  if (first.face != kNoIndex && first.face < face_lines.size()) {
    what += " (line " + std::to_string(face_lines[first.face]) + ")";
  }
  const std::size_t more = error.total() > 0 ? error.total() - 1 : 0;
  if (more > 0) {
    what += " (and " + std::to_string(more) + (more == 1 ? " more problem)" : " more problems)");
  }
  return IOError(file, where, what);
}

}  // namespace

MeshFormat format_from_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::PlyBinary;
  throw IOError(path, "",
                "unknown extension " + (ext.empty() ? std::string("(none)") : "'" + ext + "'") +
                    " (expected .obj, .off or .ply)");
}

PolygonSoup read_soup(const std::string& path) { return read_any(path).soup; }

void write_soup(const PolygonSoup& soup, const std::string& path,
                std::optional<MeshFormat> format) {
  const MeshFormat fmt = format ? *format : format_from_path(path);
  write_source(detail::WriteSource(soup), path, fmt);
}

BuildResult read_mesh(const std::string& path, const BuildOptions& options) {
  detail::SoupRead read = read_any(path);
  try {
    return build_mesh(std::move(read.soup), options);
  } catch (const BuildError& error) {
    // The fast paths keep no lines: read again, exactly, to point at the face's line.
    throw to_io_error(path, error, read_any(path, true).face_lines);
  }
}

void write_mesh(const Mesh& mesh, const std::string& path, std::optional<MeshFormat> format) {
  const MeshFormat fmt = format ? *format : format_from_path(path);
  write_source(detail::WriteSource(mesh), path, fmt);
}

// ---- shared text helpers ----

namespace detail {

void OutSink::flush() {
  if (error_ == 0 && !buffer_.empty() &&
      std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    error_ = errno != 0 ? errno : EIO;
  }
  buffer_.clear();
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find_first_of("\r\n", pos_);
  if (end == std::string_view::npos) {
    line = text_.substr(pos_);
    pos_ = text_.size();
  } else {
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (text_[end] == '\r' && pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
  }
  ++line_;
  return true;
}

bool next_token(std::string_view& rest, std::string_view& token) {
  const std::size_t begin = rest.find_first_not_of(" \t");
  if (begin == std::string_view::npos) {
    rest = {};
    return false;
  }
  const std::size_t end = std::min(rest.find_first_of(" \t", begin), rest.size());
  token = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return true;
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::string_view token;
  while (next_token(line, token)) tokens.push_back(token);
  return tokens;
}

std::string find_control_byte(std::string_view line) {
  for (char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && u != '\t') || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02x", u);
      return buf;
    }
  }
  return {};
}

NumberParse parse_double(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && token.front() == '-') return NumberParse::NotANumber;
  }
  if (token.empty()) return NumberParse::NotANumber;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out, std::chars_format::general);
  if (ec == std::errc::invalid_argument || ptr != end) return NumberParse::NotANumber;
  if (ec == std::errc::result_out_of_range) {
    // Overflow is infinite; underflow (a negative exponent) is a zero, as strtod gives.
    const std::size_t e = token.find_first_of("eE");
    if (e == std::string_view::npos || e + 1 >= token.size() || token[e + 1] != '-') {
      out = token.front() == '-' ? -HUGE_VAL : HUGE_VAL;
      return NumberParse::NotFinite;
    }
    out = token.front() == '-' ? -0.0 : 0.0;
    return NumberParse::Ok;
  }
  return std::isfinite(out) ? NumberParse::Ok : NumberParse::NotFinite;
}

std::string parse_position(const std::vector<std::string_view>& tokens, const std::string& element,
                           glm::dvec3& out) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    double value = 0;
    const NumberParse r = parse_double(tokens[i], value);
    if (r == NumberParse::NotANumber) return element + ": " + quote(tokens[i]) + " is not a number";
    if (i < 3 && r == NumberParse::NotFinite)
      return element + ": coordinate is not finite (" + quote(tokens[i]) + ")";
    if (i < 3) out[int(i)] = value;
  }
  return "";
}

bool parse_int(std::string_view token, std::int64_t& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

bool parse_uint(std::string_view token, std::uint64_t& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+' || token.front() == '-') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

void append_double(std::string& out, double value) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

void append_uint(std::string& out, std::uint64_t value) {
  char buf[24];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

void append_position_line(std::string& out, const glm::dvec3& p) {
  append_double(out, p.x);
  out += ' ';
  append_double(out, p.y);
  out += ' ';
  append_double(out, p.z);
  out += '\n';
}

void append_counted_face_line(std::string& out, std::span<const Index> face) {
  append_uint(out, face.size());
  for (const Index v : face) {
    out += ' ';
    append_uint(out, v);
  }
  out += '\n';
}

std::string count_of(std::uint64_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (char c : token.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u >= 0x7f) ? '?' : c;
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

std::string_view skip_bom(std::string_view text) {
  return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}

}  // namespace detail
}  // namespace dgp
