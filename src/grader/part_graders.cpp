// The judge's registry of parts, from DGP_GRADER_PARTS, and what the parts' judges share.

#include <array>
#include <iostream>
#include <string>

#include "grader/expected.h"
#include "grader/judge.h"
#include "grader/part.h"
#include "grader/parts/parts.h"
#include "mesh/errors.h"
#include "mesh/text.h"

namespace dgp::grader {

std::span<const PartGrader* const> part_graders() {
#define DGP_PART_GRADER(P) &P##_grader(),
  static const std::array graders = {DGP_GRADER_PARTS(DGP_PART_GRADER)};
#undef DGP_PART_GRADER
  return graders;
}

const PartGrader& part_grader(std::string_view name) {
  std::string known;
  for (const PartGrader* grader : part_graders()) {
    if (grader->name() == name) return *grader;
    known += (known.empty() ? "" : ", ") + std::string(grader->name());
  }
  throw InvalidInput("unknown grader part '" + std::string(name.substr(0, 40)) +
                     "' (known: " + known + ")");
}

Expected PartGrader::expected(const TestCase&, const Mesh&) const { return {}; }

std::optional<Verdict> send_task(const Task& task, const PartContext& context, std::size_t items,
                                 ResultBundle& bundle, double* cpu_seconds) {
  write_task(task, context.folder / "task.json");
  return context.receive(items, bundle, cpu_seconds);
}

Verdict garbled_result(const std::exception& error) {
  return {false, "garbled result",
          std::string("the runner's result cannot be read: ") + error.what()};
}

Expected expected_for(const TestCase& test, const Mesh& input, const PartContext& context) {
  return context.expected_from_files ? load_expected(test, input, context.expected_dir)
                                     : compute_expected(test, input);
}

void print_replay_heading(const TestCase& test, const std::string& input_path) {
  std::cout << test.id << ": " << test.title << "\nseed " << test.seed << "\ninput: " << input_path
            << '\n';
}

bool print_replay_verdict(const Verdict& verdict) {
  std::cout << (verdict.passed ? "passed" : "FAILED: " + terminal_safe(verdict.reason)) << '\n';
  if (!verdict.passed) std::cout << terminal_safe_block(verdict.details, "");
  return verdict.passed;
}

}  // namespace dgp::grader
