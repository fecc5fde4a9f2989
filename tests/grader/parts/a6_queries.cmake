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

# A6x: a submission borrowing the framework's exact triangle test is refused (instructor
# tree, like the other hostile submissions).
if(TARGET dgp_reference)
  add_test(NAME "cli: A6x submission calling dgp::query is refused"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${grader_work}/a6x_hostile
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/parts/a6_queries_hostile.cmake)
  set_tests_properties("cli: A6x submission calling dgp::query is refused"
                       PROPERTIES LABELS "cli;grader")
endif()
