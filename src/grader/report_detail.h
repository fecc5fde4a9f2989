#pragma once
// Shared by the report formats (report_*.cpp); not part of the grader's interface.

#include <filesystem>
#include <string>
#include <string_view>

namespace dgp::grader::detail {

// Writes `content` to a temporary file in path's directory and renames it onto `path`, so
// a reader sees the old file or the whole new one. On failure the temporary is removed.
// \throw IOError naming `path` [O(size)].
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// `text` with every byte sequence that is not valid UTF-8 replaced by U+FFFD [O(n)].
std::string valid_utf8(std::string_view text);

}  // namespace dgp::grader::detail
