#pragma once
// Submission intake: takes the student files named by the manifest from a folder or a zip,
// compiles them in the sandbox against the framework headers (refusing a compile that read
// any other file), checks their symbols, and links a runner executable from them.

#include <filesystem>
#include <string>
#include <vector>

#include "grader/sandbox.h"

namespace dgp::grader {

struct SubmissionBuild {
  bool ok = false;  // compiled, passed the symbol check and linked
  // When !ok: "compile" (compiler errors), "rejected" (symbol check, or the compile read a
  // file outside the framework's include directories, the compiler's system headers and the
  // submitted files), "intake" (unreadable zip, no manifest file present, ...), or "link".
  std::string failed_step;
  std::string message;  // the compiler's first errors, or which symbol was rejected and why
  std::filesystem::path runner;  // the linked runner, when ok
  // The same objects with the reference's local operations (runner + "-reference-ops"), for
  // the tests graded on them; empty when this build has none (the student release).
  std::filesystem::path reference_ops_runner;
  std::vector<std::string> taken_files;    // manifest files found ("student/local_ops.cpp")
  std::vector<std::string> ignored_files;  // everything else in the submission
  std::vector<std::string> missing_files;  // manifest files absent (the stubs are used)
  // Manifest files present but not taken, and why ("student/local_ops.cpp is a symbolic
  // link: not taken, the stub is used"); for GradeReport::warnings.
  std::vector<std::string> warnings;
};

// The student files a submission may contain (from the CMake list of student sources).
// \throw Error when this build has no submission recipe (submission_config.json).
const std::vector<std::string>& submission_manifest();

// Builds `submission` (a folder holding student/..., or a .zip of one, possibly nested in
// one top-level folder) inside `work_dir`, which it creates. Never throws for anything in
// the submission; \throw IOError when work_dir cannot be created, Error as above.
SubmissionBuild build_submission(const std::filesystem::path& submission,
                                 const std::filesystem::path& work_dir);

}  // namespace dgp::grader
