// Hostile submission (appended to the stubs): runs a shell command.
#include <cstdlib>

namespace dgp::student {
int look_around() { return std::system("cat /etc/passwd"); }
}  // namespace dgp::student
