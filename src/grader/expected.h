#pragma once
// Expected results: what the reference does with a test, computed by the test's part
// (PartGrader::expected: A1's operations and outcomes, A2's mesh, nothing for A6). In
// the instructor's tree they are computed by running the reference in the judge; the
// expected results of visible tests are also stored as files (tests/expected/ID.json,
// written by `dgp grade --regenerate-expected`), so a student tree without reference/
// grades its visible tests the same way. Hidden tests are never written.

#include <filesystem>
#include <vector>

#include "grader/catalog.h"
#include "grader/parts/a1_local_ops.h"
#include "grader/protocol.h"

namespace dgp::grader {

struct Expected {
  std::vector<OperationSpec> operations;  // A1's (the file format keeps them for every part)
  std::vector<Outcome> outcomes;          // the reference's, one per operation
  Mesh mesh;                              // the reference's result (packed when read from a file)
};

// True when the reference track is linked into this program.
bool reference_available();

// The test's input mesh, as the runner will read it back from the input file.
Mesh make_input(const TestCase& test);

// The runner's task for `test` on `track`, without the part's payload.
Task make_task(const TestCase& test, const std::string& track);

// The reference's expected results for `test`, from its part (PartGrader::expected).
// \throw Error when the reference is not linked or fails.
Expected compute_expected(const TestCase& test, const Mesh& input);

// The stored expected results of `test` in `dir`. \throw IOError when missing, unreadable or
// corrupt, or when it was made from another input (stale: regenerate).
Expected load_expected(const TestCase& test, const Mesh& input, const std::filesystem::path& dir);
// \throw IOError when it cannot be written; InvalidInput for a test that is not visible.
void save_expected(const TestCase& test, const Mesh& input, const Expected& expected,
                   const std::filesystem::path& dir);

// The source tree's tests/expected folder.
std::filesystem::path default_expected_dir();

// Computes and saves the expected results of every visible test matching `only`; returns
// the files written. \throw Error as compute_expected.
std::vector<std::filesystem::path> regenerate_expected(const std::filesystem::path& dir,
                                                       const std::string& only = "");

}  // namespace dgp::grader
