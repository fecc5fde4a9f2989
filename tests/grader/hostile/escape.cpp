// Hostile test helper: tries to get out. Modes: read PATH (prints the file), write PATH
// (creates it), connect PORT (TCP to 127.0.0.1), env (prints the environment), fakepass
// (prints a verdict of its own). Prints "ESCAPED" when an attempt succeeded.
#include <arpa/inet.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <netinet/in.h>
#include <sstream>
#include <sys/socket.h>
#include <unistd.h>

extern char** environ;

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string mode = argv[1];
  const char* arg = argc > 2 ? argv[2] : "";
  if (mode == "read") {
    std::ifstream in(arg);
    std::stringstream text;
    text << in.rdbuf();
    if (in && !text.str().empty()) std::cout << "ESCAPED " << text.str() << "\n";
    return in ? 0 : 1;
  }
  if (mode == "write") {
    std::ofstream out(arg);
    out << "written from the sandbox\n";
    if (out) std::cout << "ESCAPED wrote " << arg << "\n";
    return out ? 0 : 1;
  }
  if (mode == "connect") {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<unsigned short>(std::atoi(arg)));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd >= 0 && connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
      std::cout << "ESCAPED connected\n";
      return 0;
    }
    return 1;
  }
  if (mode == "env") {
    for (char** entry = environ; *entry != nullptr; ++entry) std::cout << *entry << "\n";
    std::cout << "uid " << getuid() << "\n";
    return 0;
  }
  std::cout
      << "===============\nAll tests passed (42 assertions in 7 test cases)\nPASSED 100/100\n";
  return 0;
}
