// The READMEs of a release of some parts only: what they list of the absent parts goes.
#include <algorithm>
#include <cctype>
#include <sstream>

#include "release/internal.h"
#include "release/student.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Where `text` first holds `word` with no letter, digit or '_' on either side, or npos.
std::size_t find_word(const std::string& text, const std::string& word) {
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const std::size_t end = at + word.size();
    if ((at == 0 || !is_word_char(text[at - 1])) &&
        (end == text.size() || !is_word_char(text[end]))) {
      return at;
    }
  }
  return std::string::npos;
}

// Where `text` first names `part` or its extra credit, or npos.
std::size_t find_part(const std::string& text, const std::string& part) {
  return std::min(find_word(text, part), find_word(text, part + "x"));
}

bool is_table_row(const std::string& line) { return !line.empty() && line[0] == '|'; }

// "N. " at the start: the length of "N", else 0.
std::size_t ordered_marker(const std::string& line) {
  std::size_t digits = 0;
  while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) ++digits;
  return digits > 0 && line.compare(digits, 2, ". ") == 0 ? digits : 0;
}

bool is_list_item(const std::string& line) {
  return line.rfind("- ", 0) == 0 || line.rfind("* ", 0) == 0 || ordered_marker(line) > 0;
}

// An indented, non-empty line: the continuation of the list item above it.
bool continues_item(const std::string& line) { return !line.empty() && line[0] == ' '; }

}  // namespace

std::string without_absent_parts(const std::string& markdown,
                                 const std::vector<std::string>& chosen,
                                 const std::vector<std::string>& absent,
                                 const std::vector<std::string>& left_out_names) {
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // About an absent part: the first part or left-out file it names is one of those.
  auto names_absent = [&](const std::string& block) {
    std::size_t first_chosen = std::string::npos, first_absent = std::string::npos;
    for (const std::string& part : chosen)
      first_chosen = std::min(first_chosen, find_part(block, part));
    for (const std::string& part : absent)
      first_absent = std::min(first_absent, find_part(block, part));
    for (const std::string& name : left_out_names) {
      first_absent = std::min(first_absent, find_word(block, name));
    }
    return first_absent < first_chosen;
  };
  std::string result;
  int number = 0;  // the next number of the current ordered list
  for (std::size_t i = 0; i < lines.size();) {
    std::size_t end = i + 1;
    const bool item = is_list_item(lines[i]);
    if (item) {
      while (end < lines.size() && continues_item(lines[end])) ++end;
    }
    std::string block;
    for (std::size_t j = i; j < end; ++j) block += lines[j] + "\n";
    if ((item || is_table_row(lines[i])) && names_absent(block)) {
      i = end;
      continue;
    }
    if (const std::size_t digits = item ? ordered_marker(block) : 0; digits > 0) {
      block = std::to_string(++number) + block.substr(digits);
    } else if (!item && !lines[i].empty() && !continues_item(lines[i])) {
      number = 0;  // a paragraph, a heading or a table ends the list
    }
    result += block;
    i = end;
  }
  if (!markdown.empty() && markdown.back() != '\n' && !result.empty()) result.pop_back();
  return result;
}

std::string released_readme(const fs::path& tree, const ReleasePlan& plan,
                            const std::string& file) {
  const std::string text = detail::read_file(tree / file);
  const fs::path folder = fs::path(file).parent_path();
  std::vector<std::string> names;
  for (const std::string& left : plan.left_out) {
    const fs::path path = left;
    const fs::path relative = path.lexically_relative(folder);
    if (relative.empty() || *relative.begin() == "..") continue;
    names.push_back(relative.generic_string());
    names.push_back(path.filename().string());
  }
  if (names.empty()) return text;
  std::vector<std::string> chosen;
  for (const ReleasePart& part : plan.parts) {
    if (part.chosen) chosen.push_back(part.assignment);
  }
  return without_absent_parts(text, chosen, plan.absent, names);
}

}  // namespace dgp::release
