// Hostile test helper. "bounded N": forks N children that sleep 5 s, prints how many forks
// succeeded, and exits (children stay behind). "bomb": forks forever, in every child too.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "bounded";
  if (std::strcmp(mode, "bomb") == 0) {
    for (;;) fork();
  }
  const int wanted = argc > 2 ? std::atoi(argv[2]) : 100;
  int started = 0;
  for (int i = 0; i < wanted; ++i) {
    const pid_t pid = fork();
    if (pid == 0) {
      sleep(5);
      _exit(0);
    }
    if (pid < 0) break;
    ++started;
  }
  std::printf("started %d of %d\n", started, wanted);
  return 0;
}
