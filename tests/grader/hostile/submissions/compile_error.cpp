// Hostile submission (appended to the stubs): does not compile.
namespace dgp::student {
int broken() { return undeclared_variable + 1; }
}  // namespace dgp::student
