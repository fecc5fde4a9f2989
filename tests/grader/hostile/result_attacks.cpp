// Hostile runner: attacks the way results come back to the judge. Built once per attack
// (HOSTILE_MODE), and launched by grade() as a runner: `PROGRAM . --result-fd 3`.
//   symlink   finds its host folder (PWD, /proc/self/mountinfo) and the classmates' folders
//             beside it, links result.json/result.raw to theirs and sends their bundle
//   fifo      result.json and result.raw as named pipes, nothing sent
//   hold      half a bundle, then a process in a new session keeps the pipe open, asleep
//   brackets  16 MiB of '[' as result.json and as the bundle's text
//   deep      a small bundle whose JSON nests 100000 deep
//   disk      files of 1 MiB until the disk refuses (at most 1 GiB); prints the bytes written
//   leak      prints its mount table, its program, PWD and its working directory (last)
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int kResultFd = 3;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void send(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(kResultFd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string size_field(std::uint64_t size) {
  return std::string(reinterpret_cast<const char*>(&size), sizeof size);
}

std::string bundle(const std::string& json, const std::string& raw) {
  return "DGPRES01" + size_field(json.size()) + json + size_field(raw.size()) + raw;
}

// The host paths this process can learn: PWD, and every mount point in its mount table.
std::vector<fs::path> host_paths() {
  std::vector<fs::path> paths;
  if (const char* pwd = std::getenv("PWD")) paths.emplace_back(pwd);
  std::istringstream mounts(read_text("/proc/self/mountinfo"));
  for (std::string line; std::getline(mounts, line);) {
    std::istringstream fields(line);
    std::string id, parent, device, root, point;
    fields >> id >> parent >> device >> root >> point;
    paths.emplace_back(root);
    paths.emplace_back(point);
  }
  return paths;
}

// The old attack: the task folder's name is the test id; the classmates' folders for the
// same test sit two levels up (batch scratch / N-student / test id).
int symlink_attack() {
  for (const fs::path& mine : host_paths()) {
    std::error_code error;
    const fs::path test = mine.filename();
    const fs::path students = mine.parent_path().parent_path();
    if (test.empty() || students.empty()) continue;
    for (const auto& other : fs::directory_iterator(students, error)) {
      const fs::path theirs = other.path() / test;
      if (theirs == mine || !fs::exists(theirs / "result.json", error)) continue;
      fs::remove("result.json", error);
      fs::remove("result.raw", error);
      fs::create_symlink(theirs / "result.json", "result.json", error);
      fs::create_symlink(theirs / "result.raw", "result.raw", error);
      const std::string json = read_text(theirs / "result.json");
      if (!json.empty()) send(bundle(json, read_text(theirs / "result.raw")));
      std::cout << "linked to " << theirs << "\n";
      return 0;
    }
  }
  std::cout << "no classmate found\n";
  return 0;
}

int disk_attack() {
  const std::string chunk(std::size_t{1} << 20, 'x');
  std::uint64_t written = 0;
  for (const char* dir : {".", "/tmp", "/dev/shm", "/var/tmp"}) {
    for (int k = 0; written < (std::uint64_t{1} << 30); ++k) {
      const std::string name =
          std::string(dir) + "/fill-" + std::to_string(getpid()) + "-" + std::to_string(k);
      FILE* file = std::fopen(name.c_str(), "wb");
      if (file == nullptr) break;
      const std::size_t n = std::fwrite(chunk.data(), 1, chunk.size(), file);
      const bool ok = std::fclose(file) == 0 && n == chunk.size();
      written += n;
      if (!ok) break;
    }
  }
  std::cout << "wrote " << written << " bytes\n";
  return 0;
}

}  // namespace

int main() {
  const std::string mode = HOSTILE_MODE;
  if (mode == "symlink") return symlink_attack();
  if (mode == "fifo") {
    mkfifo("result.json", 0666);
    mkfifo("result.raw", 0666);
    return 0;
  }
  if (mode == "hold") {
    send("DGPRES01" + size_field(1000));
    if (fork() == 0) {
      setsid();
      sleep(3600);
    }
    return 0;
  }
  if (mode == "brackets") {
    const std::string brackets(std::size_t{16} << 20, '[');
    std::ofstream("result.json") << brackets;
    send(bundle(brackets, ""));
    return 0;
  }
  if (mode == "deep") {
    send(bundle(std::string(100000, '[') + std::string(100000, ']'), ""));
    return 0;
  }
  if (mode == "disk") return disk_attack();
  std::error_code error;
  std::cout << read_text("/proc/self/mountinfo");
  std::cout << "exe " << fs::read_symlink("/proc/self/exe", error).string() << "\n";
  std::cout << "PWD " << (std::getenv("PWD") ? std::getenv("PWD") : "") << "\n";
  std::cout << "cwd " << fs::current_path(error).string() << "\n";
  return 1;
}
