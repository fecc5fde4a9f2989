// The untrusted runner's entry point, alone in its file so that a submission's runner can
// be linked from the student's objects and this one (submission.h).

#include "grader/runner.h"

int main(int argc, char** argv) { return dgp::grader::runner_main(argc, argv); }
