// `dgp release student`: bad input first (nothing is written), then the tree from the last
// commit, its README for students, and the checks (student_check.cpp).
#include <algorithm>
#include <cctype>
#include <ostream>
#include <sstream>

#include "mesh/errors.h"
#include "release/internal.h"
#include "release/student.h"
#include "release/student_check.h"
#include "release/student_process.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

using detail::read_file;
using detail::write_file;

// The folder must be new or empty (or --force), and never the tree, a folder holding it or
// one holding files of it.
void check_out_folder(const StudentReleaseOptions& options, const fs::path& tree) {
  if (options.out.empty()) throw InvalidInput("--out DIR is required");
  if (!fs::exists(options.out)) return;
  if (!fs::is_directory(options.out)) {
    throw InvalidInput(options.out.string() + " exists and is not a folder");
  }
  const fs::path out = fs::canonical(options.out);
  const fs::path source = fs::canonical(tree);
  if (std::mismatch(out.begin(), out.end(), source.begin(), source.end()).first == out.end()) {
    throw InvalidInput(options.out.string() + " holds the instructor's tree: choose another --out");
  }
  const bool in_tree =
      std::mismatch(source.begin(), source.end(), out.begin(), out.end()).first == source.end();
  if (in_tree && !run_process({"git", "ls-files", "--", out.string()}, source).output.empty()) {
    throw InvalidInput(options.out.string() +
                       " is a folder of the instructor's tree: choose a folder outside it");
  }
  if (!fs::is_empty(options.out) && !options.force) {
    throw InvalidInput(options.out.string() +
                       " exists and is not empty: choose a new folder, or --force to replace "
                       "its content");
  }
}

void clear_folder(const fs::path& folder) {
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    fs::remove_all(entry.path());
  }
}

// The text of README.md from the line `start` (excluded) to the next "## " heading.
std::string readme_section(const std::string& readme, const std::string& start) {
  const std::size_t at = readme.find("\n" + start + "\n");
  if (at == std::string::npos) throw Error("README.md has no section '" + start + "'");
  const std::size_t begin = at + start.size() + 2;
  const std::size_t end = readme.find("\n## ", begin);
  return readme.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// Paragraphs (blank-line separated) without those starting with `drop`; sentences naming
// instructors are left out of the others.
std::string for_students_only(const std::string& text, const std::string& drop) {
  std::string result;
  std::istringstream in(text);
  std::string paragraph, line;
  auto flush = [&] {
    if (!paragraph.empty() && (drop.empty() || paragraph.rfind(drop, 0) != 0)) {
      std::string kept;
      for (std::size_t begin = 0; begin < paragraph.size();) {  // sentences and "; " clauses
        std::size_t end = begin;
        while (end + 1 < paragraph.size() &&
               !((paragraph[end] == '.' || paragraph[end] == ';') &&
                 std::isspace(static_cast<unsigned char>(paragraph[end + 1])))) {
          ++end;
        }
        end = std::min(end + 2, paragraph.size());
        const std::string clause = paragraph.substr(begin, end - begin);
        if (clause.find("instructor") == std::string::npos) kept += clause;
        begin = end;
      }
      while (!kept.empty() && std::isspace(static_cast<unsigned char>(kept.back())))
        kept.pop_back();
      if (!kept.empty() && kept.back() == ';') kept.back() = '.';
      if (!kept.empty()) kept += '\n';
      if (!kept.empty()) result += kept + "\n";
    }
    paragraph.clear();
  };
  while (std::getline(in, line)) {
    if (line.empty()) {
      flush();
    } else {
      paragraph += line + "\n";
    }
  }
  flush();
  return result;
}

std::string parts_table(const ReleasePlan& plan) {
  std::string table =
      "Each part is one file in `student/`. Its stubs throw `NotImplemented`, naming the "
      "function and its handout section; the contract of every function is written once, in "
      "the header named here.\n\n| part | your file | handout | contracts |\n| --- | --- | --- | "
      "--- |\n";
  for (const ReleasePart& part : plan.parts) {
    if (!part.chosen) continue;
    auto cell = [](const std::string& path) { return path.empty() ? "-" : "`" + path + "`"; };
    table += "| " + part.assignment + " | " + cell(part.student_file) + " | " + cell(part.handout) +
             " | " + cell(part.contract) + " |\n";
  }
  std::string later;
  for (const ReleasePart& part : plan.parts) {
    if (!part.chosen) later += (later.empty() ? "" : ", ") + part.assignment;
  }
  if (!later.empty()) {
    table += "\nNot released yet: " + later +
             ". Their files in `student/` are here only so the framework builds; leave them as "
             "they are.\n";
  }
  return table;
}

void replace_all(std::string& text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    text.replace(at, key.size(), value);
    at += value.size();
  }
}

// README.md of the release: the template src/release/student_readme.md filled from the
// instructor's README (its opening and "For students") and the parts.
std::string student_readme(const fs::path& tree, const ReleasePlan& plan) {
  const std::string readme = read_file(tree / "README.md");
  std::string text = read_file(tree / "src/release/student_readme.md");
  const std::size_t title_end = readme.find('\n');
  const std::size_t first_section = readme.find("\n## ");
  const std::string opening = readme.substr(title_end + 1, first_section - title_end - 1);
  replace_all(text, "@OPENING@", for_students_only(opening, ""));
  replace_all(text, "@PARTS@", parts_table(plan));
  replace_all(text, "@FOR_STUDENTS@",
              for_students_only(readme_section(readme, "## For students"), "**Your files.**"));
  return text;
}

// The chosen assignments, when some parts are absent: the release's catalog holds theirs.
std::string released_assignments(const ReleasePlan& plan) {
  std::string text =
      "# The assignments of this tree, one a line: dgp grades and lists only their tests.\n";
  for (const ReleasePart& part : plan.parts) {
    if (part.chosen) text += part.assignment + "\n";
  }
  return text;
}

void write_student_tree(const fs::path& tree, const ReleasePlan& plan, const fs::path& out) {
  for (const std::string& file : plan.files) {
    fs::create_directories((out / file).parent_path());
    if (fs::path(file).filename() == "README.md" && file != "README.md") {
      write_file(out / file, released_readme(tree, plan, file));
    } else {
      fs::copy_file(tree / file, out / file, fs::copy_options::overwrite_existing);
    }
  }
  if (!plan.absent.empty()) {
    fs::create_directories((out / kReleasedAssignmentsFile).parent_path());
    write_file(out / kReleasedAssignmentsFile, released_assignments(plan));
  }
  // The tree's own files (its CI workflow), verbatim.
  const fs::path templates = tree / "src/release/student_tree";
  if (fs::is_directory(templates)) {
    fs::copy(templates, out, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  write_file(out / "README.md", student_readme(tree, plan));
}

}  // namespace

int make_student_release(const ReleaseSource& source, const StudentReleaseOptions& options,
                         std::ostream& log) {
  check_out_folder(options, source.tree);
  const std::string warning = detail::check_reference_committed(source.tree, "", options.force);
  if (!warning.empty()) log << warning << '\n';
  ScratchDir committed_tree("dgp-release-commit");
  detail::export_last_commit(source.tree, committed_tree.path());
  ReleaseSource committed = source;
  committed.tree = committed_tree.path();
  const ReleasePlan plan = plan_student_release(committed, options);

  fs::create_directories(options.out);
  clear_folder(options.out);
  write_student_tree(committed.tree, plan, options.out);
  log << "release student: wrote " << plan.files.size() << " files of the last commit to "
      << options.out.string() << " (parts:";
  for (const ReleasePart& part : plan.parts) {
    const bool absent = !part.chosen && options.others == OthersMode::Absent;
    log << ' ' << part.assignment << (part.chosen ? "" : absent ? " (absent)" : " (present)");
  }
  log << ")\n";
  return check_student_release(committed, options, log);
}

}  // namespace dgp::release
