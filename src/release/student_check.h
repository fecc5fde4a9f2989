#pragma once
// The checks of a written student release, made in a scratch copy of options.out.

#include <iosfwd>

#include "release/student.h"

namespace dgp::release {

// Leak checks (leaks.h) and the README's paths; a graded run of the stubs with this dgp
// (`dgp grade --submission`); unless options.skip_build, `./lab grade` in the copy (it
// configures and builds as the README says, and must grade the stubs at 0) and the symbol
// check of its objects; with options.full_check, `./lab test`. `committed` is the tree the
// release was made from. Prints each failure naming its file; returns 0 or 1.
int check_student_release(const ReleaseSource& committed, const StudentReleaseOptions& options,
                          std::ostream& log);

}  // namespace dgp::release
