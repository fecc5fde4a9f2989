// File writing and text hygiene shared by the report formats.
#include <cerrno>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "grader/report_detail.h"
#include "mesh/errors.h"
#include "mesh/text.h"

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
    if (const std::size_t n = utf8_sequence_length(text, i); n > 0) {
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
