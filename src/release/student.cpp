// The starter tree's files: which parts there are (from the function list and student/),
// what is instructor-only, and what an absent part loses.
#include "release/student.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <string_view>

#include "mesh/errors.h"
#include "release/internal.h"
#include "release/leaks.h"

namespace dgp::release {
namespace fs = std::filesystem;
namespace {

using detail::read_file;

bool defines_function(const std::vector<std::string>& tokens, const std::string& name) {
  for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (tokens[i] == name && tokens[i + 1] == "(") return true;
  }
  return false;
}

// A file named for assignment A: "A2-subdivision.md", "A1.flip.interior.json", and A's
// extra credit "A1x.dissolve.json".
bool named_for(const fs::path& file, const std::string& assignment) {
  const std::string name = file.filename().string();
  for (const std::string& prefix : {assignment, assignment + "x"}) {
    if (name.size() > prefix.size() && name.rfind(prefix, 0) == 0 &&
        std::string_view("-._").find(name[prefix.size()]) != std::string_view::npos) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> assignments_of(const ReleaseSource& source) {
  std::vector<std::string> known;
  for (const PartFunction& function : source.functions) {
    if (std::find(known.begin(), known.end(), function.assignment) == known.end()) {
      known.push_back(function.assignment);
    }
  }
  return known;
}

// What an absent part loses: its handouts and figures, and the scenes that run its functions.
bool absent_part_file(const ReleaseSource& source, const fs::path& tree, const std::string& file,
                      const std::string& assignment) {
  const fs::path path = file;
  if (file.rfind("handouts/", 0) == 0) return named_for(path, assignment);
  if (file.rfind("scenes/", 0) == 0 && path.extension() == ".json") {
    const std::string text = read_file(tree / path);
    return std::any_of(source.functions.begin(), source.functions.end(),
                       [&](const PartFunction& function) {
                         return function.assignment == assignment &&
                                text.find("\"" + function.name + "\"") != std::string::npos;
                       });
  }
  return false;
}

// src/release/student_instructor_only.txt of `tree`: its paths and folder prefixes.
std::vector<std::string> instructor_only_paths(const fs::path& tree) {
  std::vector<std::string> paths;
  std::istringstream lines(read_file(tree / "src/release/student_instructor_only.txt"));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string path;
    if (words >> path && path[0] != '#') paths.push_back(path);
  }
  return paths;
}

bool instructor_only(const std::vector<std::string>& paths, const std::string& file) {
  return std::any_of(paths.begin(), paths.end(), [&](const std::string& path) {
    return path.back() == '/' ? file.rfind(path, 0) == 0 : file == path;
  });
}

}  // namespace

std::vector<ReleasePart> release_parts(const ReleaseSource& source,
                                       const std::vector<std::string>& tracked_files) {
  std::vector<std::pair<std::string, std::vector<std::string>>> student_files;
  for (const std::string& file : tracked_files) {
    const fs::path path = file;
    if (path.parent_path() == "student" && path.extension() == ".cpp") {
      student_files.emplace_back(file, code_tokens(read_file(source.tree / path), true));
    }
  }
  std::vector<ReleasePart> parts;
  for (const PartFunction& function : source.functions) {
    const auto file = std::find_if(student_files.begin(), student_files.end(), [&](const auto& f) {
      return defines_function(f.second, function.name);
    });
    if (file == student_files.end()) {
      throw InvalidInput(function.name + " (" + function.assignment +
                         ") is defined in no file of student/");
    }
    const auto known = std::find_if(parts.begin(), parts.end(), [&](const ReleasePart& part) {
      return part.assignment == function.assignment;
    });
    if (known != parts.end()) continue;
    ReleasePart part;
    part.assignment = function.assignment;
    part.student_file = file->first;
    const std::string contract = "src/assignment/" + fs::path(file->first).stem().string() + ".h";
    if (std::find(tracked_files.begin(), tracked_files.end(), contract) != tracked_files.end()) {
      part.contract = contract;
    }
    for (const std::string& tracked : tracked_files) {
      const fs::path path = tracked;
      if (path.parent_path() == "handouts" && path.extension() == ".md" &&
          named_for(path, part.assignment)) {
        part.handout = tracked;
        break;
      }
    }
    parts.push_back(part);
  }
  return parts;
}

ReleasePlan plan_student_release(const ReleaseSource& source,
                                 const StudentReleaseOptions& options) {
  std::vector<std::string> tracked;
  for (const fs::path& file : release_files(source.tree)) tracked.push_back(file.generic_string());
  ReleasePlan plan;
  plan.parts = release_parts(source, tracked);
  const std::vector<std::string> known = assignments_of(source);
  for (const std::string& asked : options.assignments) {
    if (std::find(known.begin(), known.end(), asked) == known.end()) {
      std::string list;
      for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
      throw InvalidInput("unknown assignment '" + asked + "' (the parts are " + list + ")");
    }
  }
  for (ReleasePart& part : plan.parts) {
    part.chosen = options.assignments.empty() ||
                  std::find(options.assignments.begin(), options.assignments.end(),
                            part.assignment) != options.assignments.end();
  }
  const std::vector<std::string> excluded = instructor_only_paths(source.tree);
  for (const std::string& file : tracked) {
    if (instructor_only(excluded, file)) continue;
    const bool dropped =
        options.others == OthersMode::Absent &&
        std::any_of(plan.parts.begin(), plan.parts.end(), [&](const ReleasePart& part) {
          return !part.chosen && absent_part_file(source, source.tree, file, part.assignment);
        });
    (dropped ? plan.left_out : plan.files).push_back(file);
  }
  if (options.others == OthersMode::Absent) {
    for (const ReleasePart& part : plan.parts) {
      if (!part.chosen) plan.absent.push_back(part.assignment);
    }
  }
  return plan;
}

}  // namespace dgp::release
