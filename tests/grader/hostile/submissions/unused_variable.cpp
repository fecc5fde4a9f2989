// Not hostile (appended to the stubs): half-written code with a variable set but never
// used, which must build with a warning, not fail.
namespace dgp::student {
int half_written() {
  int count = 0;
  count = 1;
  return 0;
}
}  // namespace dgp::student
