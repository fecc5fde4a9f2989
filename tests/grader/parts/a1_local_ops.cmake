# Part A1's `dgp replay` through the binary (tests/grader/core.cmake dgp_grader_cli_test).
# The instructor's tree: the reference is linked.
if(TARGET dgp_reference)
  dgp_grader_cli_test("replay on the reference" CODE 0
                      ARGS replay A1.flip.random_icosphere --track reference -o ${grader_work}/replay
                      STDOUT "input: .*A1.flip.random_icosphere.input.obj\n.*passed")
  dgp_grader_cli_test("replay on the stubs" CODE 1 ARGS replay A1.split.boundary -o ${grader_work}/replay
                      STDOUT "FAILED: not implemented\nsplit_edge is not implemented yet")
endif()
