#include "release/leaks.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "grader/submission_internal.h"
#include "mesh/errors.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_cpp_file(const fs::path& path) {
  static const std::set<std::string> extensions = {".cpp", ".h", ".hpp", ".cc", ".c", ".inl"};
  return extensions.count(path.extension().string()) > 0;
}

// Text: no NUL byte in the first 8 KiB.
bool is_text(const std::string& bytes) {
  return bytes.find('\0') >= std::min<std::size_t>(bytes.size(), 8192);
}

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string join(const std::vector<std::string>& tokens, std::size_t begin, std::size_t end) {
  std::string text;
  for (std::size_t i = begin; i < end; ++i) {
    if (i > begin) text += ' ';
    text += tokens[i];
  }
  return text;
}

// The name before the parameter list that the '{' at `brace` closes (qualifiers such as
// const skipped): a function's body. "" when the brace follows no parameter list.
std::string function_before(const std::vector<std::string>& tokens, std::size_t brace) {
  static const std::set<std::string> qualifiers = {"const", "noexcept", "override", "final",
                                                   "mutable"};
  std::size_t i = brace;
  while (i > 0 && qualifiers.count(tokens[i - 1]) > 0) --i;
  if (i == 0 || tokens[i - 1] != ")") return "";
  int depth = 0;
  for (std::size_t j = i; j-- > 0;) {
    if (tokens[j] == ")") ++depth;
    if (tokens[j] == "(" && --depth == 0) return j > 0 ? tokens[j - 1] : "(anonymous)";
  }
  return "";
}

}  // namespace

std::string to_string(const Leak& leak) { return leak.file + ": " + leak.what; }

std::vector<std::string> code_tokens(std::string_view text, bool cpp) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (cpp && text.compare(i, 2, "//") == 0) {
      i = std::min(text.find('\n', i), text.size());
    } else if (cpp && text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string_view::npos ? text.size() : end + 2;
    } else if (c == '"') {  // a string literal, up to its closing quote or the line's end
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"' && text[j] != '\n') j += text[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, text.size());
      tokens.emplace_back(text.substr(i, j - i));
      i = j;
    } else if (is_word_char(c)) {
      std::size_t j = i;
      while (j < text.size() && is_word_char(text[j])) ++j;
      tokens.emplace_back(text.substr(i, j - i));
      i = j;
    } else {
      tokens.emplace_back(1, c);
      ++i;
    }
  }
  return tokens;
}

std::vector<fs::path> release_files(const fs::path& root) {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path relative = it->path().lexically_relative(root);
    if (it.depth() == 0 && it->is_directory() && (relative == ".git" || relative == "build")) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file()) {
      files.push_back(relative);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ReferenceBody> reference_bodies(const fs::path& tree, std::size_t min_tokens) {
  std::vector<ReferenceBody> bodies;
  const fs::path reference = tree / "reference";
  if (!fs::is_directory(reference)) return bodies;
  for (const fs::path& relative : release_files(reference)) {
    if (!is_cpp_file(relative)) continue;
    const std::vector<std::string> tokens =
        code_tokens(read_bytes(reference / relative), /*cpp=*/true);
    std::size_t depth = 0, body_depth = 0, body_start = 0;
    std::string function;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (tokens[i] == "{") {
        if (body_depth == 0) {
          function = function_before(tokens, i);
          if (!function.empty()) {
            body_depth = depth + 1;
            body_start = i;
          }
        }
        ++depth;
      } else if (tokens[i] == "}" && depth > 0) {
        if (body_depth == depth) {
          const std::size_t count = i + 1 - body_start;
          if (count >= min_tokens) {
            bodies.push_back({("reference" / relative).generic_string(), function,
                              join(tokens, body_start, i + 1), count});
          }
          body_depth = 0;
        }
        --depth;
      }
    }
  }
  return bodies;
}

std::vector<Leak> find_reference_files(const fs::path& release, const fs::path& instructor_tree) {
  std::map<std::string, std::string> reference_contents;  // bytes -> its path
  const fs::path reference = instructor_tree / "reference";
  if (fs::is_directory(reference)) {
    for (const fs::path& relative : release_files(reference)) {
      reference_contents.emplace(read_bytes(reference / relative),
                                 ("reference" / relative).generic_string());
    }
  }
  std::vector<Leak> leaks;
  for (const fs::path& relative : release_files(release)) {
    const std::string file = relative.generic_string();
    if (*relative.begin() == "reference") {
      leaks.push_back({file, "is a file of reference/"});
      continue;
    }
    const auto same = reference_contents.find(read_bytes(release / relative));
    if (same != reference_contents.end()) {
      leaks.push_back({file, "is a copy of " + same->second});
    }
  }
  return leaks;
}

std::vector<Leak> find_reference_bodies(const fs::path& release,
                                        const std::vector<ReferenceBody>& bodies) {
  std::vector<Leak> leaks;
  for (const fs::path& relative : release_files(release)) {
    const std::string bytes = read_bytes(release / relative);
    if (!is_text(bytes)) continue;
    const std::vector<std::string> tokens = code_tokens(bytes, is_cpp_file(relative));
    const std::string text = join(tokens, 0, tokens.size());
    for (const ReferenceBody& body : bodies) {
      if (text.find(body.text) != std::string::npos) {
        leaks.push_back({relative.generic_string(), "holds the body of " + body.function + " (" +
                                                        body.file + ", " +
                                                        std::to_string(body.tokens) + " tokens)"});
      }
    }
  }
  return leaks;
}

std::vector<Leak> find_test_ids(const fs::path& release, const std::vector<std::string>& ids) {
  std::vector<Leak> leaks;
  for (const fs::path& relative : release_files(release)) {
    const std::string bytes = read_bytes(release / relative);
    if (!is_text(bytes)) continue;
    for (const std::string& id : ids) {
      for (std::size_t at = bytes.find(id); at != std::string::npos; at = bytes.find(id, at + 1)) {
        const bool starts = at == 0 || (!is_word_char(bytes[at - 1]) && bytes[at - 1] != '.');
        const std::size_t end = at + id.size();
        const bool ends = end == bytes.size() || !is_word_char(bytes[end]);
        if (starts && ends) {
          leaks.push_back({relative.generic_string(), "names the hidden test " + id});
          break;
        }
      }
    }
  }
  return leaks;
}

std::vector<Leak> find_reference_symbols(const fs::path& build_dir) {
  std::vector<Leak> leaks;
  for (const fs::path& relative : release_files(build_dir)) {
    if (relative.extension() != ".o") continue;
    const std::string file = relative.generic_string();
    grader::detail::ObjectFile object;
    try {
      object = grader::detail::read_object(read_bytes(build_dir / relative));
    } catch (const Error& error) {
      leaks.push_back({file, std::string("cannot be checked: ") + error.what()});
      continue;
    }
    for (const grader::detail::ObjectSymbol& symbol : object.symbols) {
      if (symbol.name.rfind("dgp::reference::", 0) == 0) {
        leaks.push_back({file, (symbol.defined ? "defines " : "uses ") + symbol.name});
        break;
      }
    }
  }
  return leaks;
}

}  // namespace dgp::release
