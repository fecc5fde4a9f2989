#include "grader/runner.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <exception>
#include <iostream>
#include <string_view>
#include <unistd.h>

#include "grader/part.h"
#include "grader/raw_dump.h"
#include "mesh/errors.h"
#include "mesh/io.h"

namespace dgp::grader {

RunResult execute_task(const Task& task, Mesh& mesh) {
  RunResult result;
  result.mesh = task.mesh;
  const Track* graded = nullptr;
  const Track* local = nullptr;
  const PartRunner* part = nullptr;
  try {
    local = &track_named(task.local_ops_track.empty() ? task.track : task.local_ops_track);
    graded = &track_named(task.track);  // the graded side must be linked too
    if (graded->local_operations_only)
      throw InvalidInput("track '" + task.track +
                         "' holds only its local operations in this runner: it can lend them "
                         "(local_ops_track) but cannot be graded here");
    part = &part_runner(task.part);
  } catch (const std::exception& error) {
    result.stopped = error.what();
    return result;
  }
  part->run(task, *graded, *local, mesh, result);
  return result;
}

namespace {

// Writes all of `bytes` to `fd`. \throw Error when the pipe is closed or fails.
void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(std::string("cannot send the result (") + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

int run_task_folder(const std::filesystem::path& folder, int result_fd) {
  Task task;
  Mesh mesh;
  try {
    task = read_task(folder / "task.json");
    BuildOptions options;
    options.isolated = IsolatedVertices::Keep;
    mesh = read_mesh((folder / task.input).string(), options).mesh;
  } catch (const std::exception& error) {
    std::cerr << "dgp-runner: " << error.what() << '\n';
    return 2;
  }
  const RunResult result = execute_task(task, mesh);
  try {
    if (result_fd >= 0) {
      write_all(result_fd, encode_result_bundle(result, raw_dump_bytes(mesh)));
      close(result_fd);
    } else {
      write_raw_dump(mesh, folder / task.mesh);
      write_result(result, folder / "result.json");
    }
  } catch (const std::exception& error) {
    std::cerr << "dgp-runner: " << error.what() << '\n';
    return 2;
  }
  return 0;
}

int runner_main(int argc, char** argv) {
  const bool to_fd = argc == 4 && std::string_view(argv[2]) == "--result-fd";
  if (argc != 2 && !to_fd) {
    std::cerr << "usage: dgp-runner TASK_FOLDER [--result-fd N] (reads task.json, writes "
                 "result.json, or the result to descriptor N)\n";
    return 2;
  }
  int fd = -1;
  if (to_fd) {
    const std::string_view text = argv[3];
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), fd);
    if (error != std::errc() || end != text.data() + text.size() || fd < 0) {
      std::cerr << "dgp-runner: --result-fd wants a descriptor number, not '" << text << "'\n";
      return 2;
    }
  }
  return run_task_folder(argv[1], fd);
}

}  // namespace dgp::grader
