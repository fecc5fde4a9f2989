// dgp release autograder: checks the options and that reference/ is committed, exports the
// last commit and stages the bundle from it in a scratch folder, zips it beside FILE.zip,
// then renames it onto FILE.zip (never a half-written bundle).
#include "release/autograder.h"

#include <ostream>
#include <string>
#include <system_error>
#include <unistd.h>

#include "grader/catalog.h"
#include "grader/submission.h"
#include "mesh/errors.h"
#include "release/autograder_internal.h"
#include "release/internal.h"

namespace dgp::release {
namespace {

namespace fs = std::filesystem;

constexpr const char* kWhere = "dgp release autograder: ";

void check_out(const AutograderOptions& options) {
  const fs::path& out = options.out;
  if (out.empty() || out.extension() != ".zip") {
    throw InvalidInput(std::string(kWhere) + "--out must name a .zip file (got '" + out.string() +
                       "')");
  }
  std::error_code error;
  const auto status = fs::symlink_status(out, error);
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status)) {
      throw InvalidInput(std::string(kWhere) + out.string() + " exists and is not a file");
    }
    if (!options.force) {
      throw InvalidInput(std::string(kWhere) + out.string() + " exists; --force replaces it");
    }
  }
  const fs::path parent = fs::absolute(out).parent_path();
  if (!fs::is_directory(parent, error)) {
    throw InvalidInput(std::string(kWhere) + "the folder " + parent.string() + " does not exist");
  }
}

// A scratch folder removed with its contents when it goes out of scope.
class Scratch {
 public:
  explicit Scratch(const fs::path& near) {
    std::string pattern = (near / ".dgp-autograder-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw IOError(near.string(), "", std::string(kWhere) + "cannot make a scratch folder");
    }
    path_ = pattern;
  }
  ~Scratch() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

void write_autograder_bundle(const AutograderOptions& options, std::ostream& log) {
  check_out(options);
  if (!grader::has_hidden_tests()) {
    throw Error(std::string(kWhere) + "this build has no hidden tests (reference/grading/)");
  }
  const fs::path tree = options.tree.empty() ? fs::path(DGP_RELEASE_SOURCE_DIR) : options.tree;
  const std::string warning = detail::check_reference_committed(tree, kWhere, options.force);
  if (!warning.empty()) log << warning << '\n';
  const fs::path out = fs::absolute(options.out);
  // Beside FILE.zip, so that the last rename stays on one file system.
  const Scratch scratch(out.parent_path());
  const fs::path committed = scratch.path() / "commit";
  fs::create_directory(committed);
  detail::export_last_commit(tree, committed);
  const fs::path staging = scratch.path() / "bundle";
  detail::stage_bundle(committed, staging, grader::submission_manifest());
  const fs::path zip = scratch.path() / "bundle.zip";
  detail::zip_folder(staging, zip);
  fs::rename(zip, out);
  log << "release autograder: wrote " << options.out.string() << " from the last commit of "
      << tree.string() << '\n';
}

}  // namespace dgp::release
