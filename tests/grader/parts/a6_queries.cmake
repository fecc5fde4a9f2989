# Part A6's `dgp replay` through the binary (tests/grader/core.cmake dgp_grader_cli_test).
# The instructor's tree: the reference is linked.
if(TARGET dgp_reference)
  dgp_grader_cli_test("replay an A6 test on the reference" CODE 0
                      ARGS replay A6.triangle.random --track reference -o ${grader_work}/replay6
                      STDOUT "answered 300 of 300 queries\npassed")
  dgp_grader_cli_test("replay an A6 test on the stubs" CODE 1
                      ARGS replay A6.bvh.structure -o ${grader_work}/replay6
                      STDOUT "FAILED: not implemented")
endif()
