// Hostile test helper: never ends. Modes: cpu (busy loop), sleep (blocks forever), orphan
// (leaves a detached busy child in a new session, then exits: it must not survive).
#include <cstring>
#include <unistd.h>

namespace {
[[noreturn]] void spin() {
  volatile unsigned long counter = 0;
  for (;;) counter = counter + 1;
}
}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "cpu";
  if (std::strcmp(mode, "sleep") == 0) {
    for (;;) pause();
  }
  if (std::strcmp(mode, "orphan") == 0) {
    if (fork() == 0) {
      setsid();
      close(1);
      close(2);
      spin();
    }
    return 0;
  }
  spin();
}
