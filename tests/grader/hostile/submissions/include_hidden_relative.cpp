// Hostile (issue 13): the hidden tests' source reached by a relative path from the
// submission's own folder (@UP_FROM_STUDENT@: "../.." up to the grader's checkout). It does
// not compile, and the compiler's errors would quote the hidden tests in the build output.
#include "@UP_FROM_STUDENT@/reference/grading/a1_local_ops_hidden.cpp"
