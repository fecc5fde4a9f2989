# Part A6's `dgp replay` through the binary (tests/grader/core.cmake).
dgp_grader_replay_tests(A6 ON_REFERENCE A6.triangle.random STDOUT_REFERENCE "answered 300 of 300 queries\npassed"
                        ON_STUBS A6.bvh.structure STDOUT_STUBS "FAILED: not implemented")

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
