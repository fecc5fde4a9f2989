// File writing and text hygiene shared by the report formats.
#include <cerrno>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "grader/report_detail.h"
#include "mesh/errors.h"

namespace dgp::grader::detail {
namespace {

std::string errno_text(int code) { return std::strerror(code); }

// Writes all of `content` to fd; false (errno set) on a short or failed write.
bool write_all(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

// Length of the valid UTF-8 sequence at text[i], or 0 when it is not one: no overlong
// forms, no surrogates, nothing above U+10FFFF (RFC 3629).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c == 0xE0)
    n = 3, lo = 0xA0;
  else if (c == 0xED)
    n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF)
    n = 3;
  else if (c == 0xF0)
    n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3)
    n = 4;
  else if (c == 0xF4)
    n = 4, hi = 0x8F;
  else
    return 0;
  if (i + n > text.size() || byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  // Same directory as the target, so the rename cannot cross file systems.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string hidden = ".";  // appended piecewise: GCC 12 -O3 warns falsely on "." + string
  hidden += path.filename().string();
  hidden += ".tmp-XXXXXX";
  std::string temporary = (dir / hidden).string();
  std::vector<char> name(temporary.begin(), temporary.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw IOError(path.string(), "", "cannot write the file (" + errno_text(errno) + ")");
  temporary = name.data();
  // mkstemp makes the file private; a report is read like any output file (umask() is
  // process-wide and so not safe to query from grading threads: a fixed 0644).
  const bool written = ::fchmod(fd, 0644) == 0 && write_all(fd, content);
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    ::unlink(temporary.c_str());
    throw IOError(path.string(), "",
                  "cannot write the file (" + errno_text(written ? errno : write_errno) + ")");
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int code = errno;
    ::unlink(temporary.c_str());
    throw IOError(path.string(), "", "cannot replace the file (" + errno_text(code) + ")");
  }
}

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (const std::size_t n = utf8_length(text, i); n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
      ++i;
    }
  }
  return out;
}

}  // namespace dgp::grader::detail
