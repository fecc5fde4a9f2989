// Hostile test helper: asks for far more memory than allowed. Modes: one (a single 64 GiB
// new), touch (64 MiB blocks, written to, until the allocation fails).
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "one";
  if (std::strcmp(mode, "touch") == 0) {
    std::vector<char*> blocks;
    volatile char sink = 0;
    for (;;) {
      char* block = new char[std::size_t{64} << 20];
      std::memset(block, 1, std::size_t{64} << 20);
      sink = static_cast<char>(sink + block[12345]);  // so the writes cannot be elided
      blocks.push_back(block);
    }
  }
  volatile std::size_t size = std::size_t{64} << 30;
  char* huge = new char[size];
  huge[0] = 1;
  std::printf("allocated %p\n", static_cast<void*>(huge));
  return 0;
}
