// Zipping the staged bundle with the zip program (Debian package zip): it keeps the Unix
// modes, so setup.sh and run_autograder stay executable once Gradescope unpacks them.
#include <cerrno>
#include <cstring>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "mesh/errors.h"
#include "release/autograder_internal.h"

extern char** environ;

namespace dgp::release::detail {

void zip_folder(const std::filesystem::path& folder, const std::filesystem::path& zip) {
  const char* program = "/usr/bin/zip";
  // -X: no extra attributes (owner ids, times beyond the modification time); -y: a link
  // would be stored as a link, never followed (none is staged).
  std::vector<std::string> args = {"zip", "-q", "-r", "-X", "-y", zip.string(), "."};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, program, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) {
    throw Error(std::string("dgp release autograder: cannot run ") + program + " (" +
                std::strerror(failed) + "); install the Debian package zip");
  }
  int status = 0;
  pid_t waited = -1;
  do {
    waited = waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error("dgp release autograder: zip failed (status " + std::to_string(status) +
                ") writing " + zip.string());
  }
}

}  // namespace dgp::release::detail
