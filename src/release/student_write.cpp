// `dgp release student`: bad input first (nothing is written), then the tree from the last
// commit, its README for students, and the checks (student_check.cpp).
#include <algorithm>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>

#include "mesh/errors.h"
#include "release/student.h"
#include "release/student_check.h"
#include "release/student_process.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error("cannot write " + path.string());
}

// The folder must be new or empty (or --force), and never the tree or a folder holding it.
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
  if (!fs::is_empty(options.out) && !options.force) {
    throw InvalidInput(options.out.string() +
                       " exists and is not empty: choose a new folder, or --force to replace "
                       "its content");
  }
}

// The release is made from the last commit; reference/ edits not committed would make
// the student tree and the autograder disagree, so they stop it.
void refuse_uncommitted_reference(const fs::path& tree) {
  const ProcessResult status = run_process(
      {"git", "status", "--porcelain", "--untracked-files=no", "--", "reference"}, tree);
  if (status.exit_code != 0) {
    throw InvalidInput(tree.string() + " is not a git work tree (git status: " + status.output +
                       ")");
  }
  if (!status.output.empty()) {
    std::string files = status.output;
    std::replace(files.begin(), files.end(), '\n', ';');
    throw InvalidInput("warning: reference/ has uncommitted changes (" + files +
                       " ): the release is made from the last commit, so commit or stash them "
                       "first");
  }
}

void export_last_commit(const fs::path& tree, const fs::path& into) {
  const ProcessResult exported = run_process(
      {"sh", "-c", "git archive --format=tar HEAD | tar -x -C \"$0\"", into.string()}, tree);
  if (exported.exit_code != 0) throw Error("cannot export the last commit: " + exported.output);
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
      for (std::size_t begin = 0; begin < paragraph.size();) {
        std::size_t end = paragraph.find(". ", begin);
        end = end == std::string::npos ? paragraph.size() : end + 2;
        const std::string sentence = paragraph.substr(begin, end - begin);
        if (sentence.find("instructor") == std::string::npos) kept += sentence;
        begin = end;
      }
      result += kept + (kept.empty() || kept.back() == '\n' ? "" : "\n") + "\n";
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
    table += "\n" + later +
             " come later: their files in `student/` are here only so the framework builds; "
             "leave them as they are.\n";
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

void write_student_tree(const fs::path& tree, const ReleasePlan& plan, const fs::path& out) {
  for (const std::string& file : plan.files) {
    fs::create_directories((out / file).parent_path());
    fs::copy_file(tree / file, out / file, fs::copy_options::overwrite_existing);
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
  refuse_uncommitted_reference(source.tree);
  ScratchDir committed_tree("dgp-release-commit");
  export_last_commit(source.tree, committed_tree.path());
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
