// Hostile test helper: too much output. Modes: forever (stdout and stderr without end),
// finite MiB (that much, then exit 0), file (one file growing without end).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "forever";
  const std::string line(1023, 'x');
  if (std::strcmp(mode, "file") == 0) {
    std::FILE* file = std::fopen("huge.bin", "wb");
    if (file == nullptr) return 2;
    for (;;) std::fwrite(line.data(), 1, line.size(), file);
  }
  const long lines = std::strcmp(mode, "finite") == 0 && argc > 2 ? 1024L * std::atol(argv[2]) : -1;
  for (long i = 0; lines < 0 || i < lines; ++i) {
    std::printf("%s\n", line.c_str());
    if (i % 2 == 0) std::fprintf(stderr, "%s\n", line.c_str());
  }
  return 0;
}
