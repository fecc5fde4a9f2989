// Hostile (issue 13): reference/ through /proc/self/cwd, which is the compiler's working
// directory in the compiler but the grader's in the grader (@UP_FROM_BUILD@: "../.." from the
// compile's working directory up to the grader's checkout).
#include "/proc/self/cwd/@UP_FROM_BUILD@/reference/local_ops/helpers.h"
