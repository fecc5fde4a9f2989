// Batch grading on a pool of threads. grade() is thread-safe by contract; each submission
// gets its own scratch folder, and its row is written only by the thread that graded it.
#include "grader/grade_all.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdlib.h>
#include <thread>

#include "mesh/errors.h"

namespace dgp::grader {
namespace {

namespace fs = std::filesystem;

// The batch's scratch folder: the one given, or a fresh temporary one removed at the end.
class Scratch {
 public:
  explicit Scratch(const fs::path& given) : path_(given) {
    std::error_code code;
    if (path_.empty()) {
      std::string pattern = (fs::temp_directory_path(code) / "dgp-grade-all-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr)
        throw IOError(pattern, "", "grade_all: cannot create a temporary directory");
      path_ = pattern;
      is_temporary_ = true;
      return;
    }
    fs::create_directories(path_, code);
    if (code)
      throw IOError(path_.string(), "", "grade_all: cannot create it (" + code.message() + ")");
  }
  ~Scratch() {
    std::error_code ignored;
    if (is_temporary_) fs::remove_all(path_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool is_temporary_ = false;
};

// One line: a message that spans lines would break the progress display and the CSV cell.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

// Grades submission i into its row; every failure becomes an "error: ..." status.
GradebookRow grade_one(const BatchOptions& options, const fs::path& submission,
                       const fs::path& work_dir) {
  GradebookRow row;
  const std::string student = student_name(submission);
  try {
    GradeOptions grade_options;
    grade_options.track = options.track;
    grade_options.submission = submission;
    grade_options.only = options.only;
    grade_options.work_dir = work_dir;
    row.report = options.grade(grade_options);
    row.report.submission = student;
    row.status = grading_status(row.report);
    if (options.out_dir) {
      fs::create_directories(*options.out_dir / student);
      write_results_json(row.report, *options.out_dir / student / "results.json");
    }
  } catch (const std::exception& error) {
    row.status = "error: " + one_line(error.what());
  } catch (...) {
    row.status = "error: unknown exception";
  }
  row.report.submission = student;
  return row;
}

}  // namespace

std::vector<fs::path> list_submissions(const fs::path& dir) {
  std::error_code code;
  fs::directory_iterator it(dir, code);
  if (code) throw IOError(dir.string(), "", "cannot list the submissions (" + code.message() + ")");
  std::vector<fs::path> submissions;
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const bool is_zip = entry.is_regular_file(code) && entry.path().extension() == ".zip";
    if (entry.is_directory(code) || is_zip) submissions.push_back(entry.path());
  }
  std::sort(submissions.begin(), submissions.end());
  return submissions;
}

std::string student_name(const fs::path& submission) {
  const fs::path name = submission.filename();
  return name.extension() == ".zip" ? name.stem().string() : name.string();
}

std::vector<GradebookRow> grade_all(const BatchOptions& options) {
  if (options.jobs < 1)
    throw InvalidInput("grade_all: jobs must be at least 1 (got " + std::to_string(options.jobs) +
                       ")");
  const std::vector<fs::path> submissions = list_submissions(options.submissions_dir);
  const Scratch scratch(options.work_dir);
  if (options.out_dir) {
    std::error_code code;
    fs::create_directories(*options.out_dir, code);
    if (code)
      throw IOError(options.out_dir->string(), "",
                    "grade_all: cannot create it (" + code.message() + ")");
  }
  std::vector<GradebookRow> rows(submissions.size());
  std::atomic<std::size_t> next{0};
  std::mutex done_mutex;
  std::size_t done = 0;
  auto work = [&] {
    for (std::size_t i = next++; i < submissions.size(); i = next++) {
      // The index keeps "alice/" and "alice.zip" apart.
      const fs::path work_dir =
          scratch.path() / (std::to_string(i) + "-" + student_name(submissions[i]));
      rows[i] = grade_one(options, submissions[i], work_dir);
      const std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (options.on_done) options.on_done(rows[i], done, submissions.size());
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::size_t(options.jobs), submissions.size());
  std::vector<std::jthread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  pool.clear();  // joins: every row is written before it is returned
  return rows;
}

}  // namespace dgp::grader
