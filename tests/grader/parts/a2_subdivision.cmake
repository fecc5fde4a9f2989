# Part A2's `dgp replay` through the binary (tests/grader/core.cmake dgp_grader_cli_test).
# The instructor's tree: the reference is linked.
if(TARGET dgp_reference)
  dgp_grader_cli_test("replay an A2 test on the reference" CODE 0
                      ARGS replay A2.loop.two_levels --track reference -o ${grader_work}/replay2
                      STDOUT "ran: returned\npassed")
  dgp_grader_cli_test("replay an A2 test on the stubs" CODE 1
                      ARGS replay A2.catmull_clark.cube -o ${grader_work}/replay2
                      STDOUT "FAILED: not implemented\ncatmull_clark_subdivide is not implemented yet [(]handout A2 §3[)]")
endif()
