# Tests of the grader's core (src/grader/core.cmake): the runner <-> judge protocol and raw
# dump, the catalog, the judge, expected results and grade() end to end, and the CLI.
if(NOT TARGET dgp_grader)
  return()
endif()

dgp_add_test(grader_protocol_test ${CMAKE_CURRENT_SOURCE_DIR}/protocol_test.cpp)
target_link_libraries(grader_protocol_test PRIVATE dgp_grader_runner)

# The judge needs the reference (instructor tree); the student release has no such test.
if(TARGET dgp_reference)
  dgp_add_test(grader_core_test ${CMAKE_CURRENT_SOURCE_DIR}/catalog_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/judge_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/grade_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/refusal_rules_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/replay_step_test.cpp)
  target_link_libraries(grader_core_test PRIVATE dgp_grader dgp_reference dgp_student)
  target_compile_definitions(grader_core_test PRIVATE DGP_RUNNER_PATH="$<TARGET_FILE:dgp-runner>")
  add_dependencies(grader_core_test dgp-runner)
  # A6 (closest-point queries) in the grader: catalog, protocol, grade() and the judge.
  dgp_add_test(grader_a6_test ${CMAKE_CURRENT_SOURCE_DIR}/catalog_a6_test.cpp)
  target_link_libraries(grader_a6_test PRIVATE dgp_grader dgp_reference dgp_student)
  add_dependencies(grader_a6_test dgp-runner)
  # A2 (subdivision) in the grader: catalog coverage, protocol, grade() and the judge.
  dgp_add_test(grader_a2_test ${CMAKE_CURRENT_SOURCE_DIR}/catalog_a2_test.cpp)
  target_link_libraries(grader_a2_test PRIVATE dgp_grader dgp_reference dgp_student)
  add_dependencies(grader_a2_test dgp-runner dgp-reference-runner)
endif()

# dgp grade / dgp replay through the binary, as a user runs them.
set(grader_check ${PROJECT_SOURCE_DIR}/tests/cli/check_dgp.cmake)
set(grader_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${grader_work})
function(dgp_grader_cli_test name)
  cmake_parse_arguments(T "" "CODE;STDOUT;NOT_STDOUT;STDERR" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  set(defines -DDGP=$<TARGET_FILE:dgp> -DARGS=${args} -DCODE=${T_CODE})
  foreach(key STDOUT NOT_STDOUT STDERR)
    if(DEFINED T_${key})
      list(APPEND defines -D${key}=${T_${key}})
    endif()
  endforeach()
  add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} ${defines} -P ${grader_check}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: ${name}" PROPERTIES LABELS "cli;grader")
endfunction()

dgp_grader_cli_test("grade --list" CODE 0 ARGS grade --list
                    STDOUT "A1.flip.interior +4 pt +visible.*\nA1: [0-9]+ points in [0-9]+ tests\nA1x \\(extra credit\\): [0-9]+ points")
dgp_grader_cli_test("grade --list --only" CODE 0 ARGS grade --list --only A1x.*
                    STDOUT "^A1x\\." NOT_STDOUT "A1\\.flip")
dgp_grader_cli_test("grade no matching test" CODE 2 ARGS grade --only no.such.test
                    STDERR "no test matches")
dgp_grader_cli_test("grade missing runner" CODE 2 ARGS grade --runner ${grader_work}/none --only A1.flip.interior
                    STDERR "no runner executable")
# The instructor's tree: the stubs are still stubs, and the reference is linked.
if(TARGET dgp_reference)
  dgp_grader_cli_test("grade student stubs" CODE 0 ARGS grade --only A1.split.*
                      STDOUT "not implemented.*Total +0/.*replay: [.]/lab replay A1.split")
  dgp_grader_cli_test("grade --track reference" CODE 0
                      ARGS grade --track reference --only A1.collapse.* --results-json ${grader_work}/results.json
                      STDOUT "Total +[0-9]+/[0-9]+ +100.0%" NOT_STDOUT "not implemented")
  dgp_grader_cli_test("grade --expected-files" CODE 0 ARGS grade --track reference --expected-files --only A1.tri*
                      STDOUT "Total +[0-9]+/[0-9]+ +100.0%")
  dgp_grader_cli_test("replay on the reference" CODE 0
                      ARGS replay A1.flip.random_icosphere --track reference -o ${grader_work}/replay
                      STDOUT "input: .*A1.flip.random_icosphere.input.obj\n.*passed")
  dgp_grader_cli_test("replay on the stubs" CODE 1 ARGS replay A1.split.boundary -o ${grader_work}/replay
                      STDOUT "FAILED: not implemented\nsplit_edge is not implemented yet")
  dgp_grader_cli_test("replay an A6 test on the reference" CODE 0
                      ARGS replay A6.triangle.random --track reference -o ${grader_work}/replay6
                      STDOUT "answered 300 of 300 queries\npassed")
  dgp_grader_cli_test("replay an A6 test on the stubs" CODE 1
                      ARGS replay A6.bvh.structure -o ${grader_work}/replay6
                      STDOUT "FAILED: not implemented")
  dgp_grader_cli_test("replay an A2 test on the reference" CODE 0
                      ARGS replay A2.loop.two_levels --track reference -o ${grader_work}/replay2
                      STDOUT "ran: returned\npassed")
  dgp_grader_cli_test("replay an A2 test on the stubs" CODE 1
                      ARGS replay A2.catmull_clark.cube -o ${grader_work}/replay2
                      STDOUT "FAILED: not implemented\ncatmull_clark_subdivide is not implemented yet [(]handout A2 §3[)]")
endif()
dgp_grader_cli_test("replay unknown test" CODE 2 ARGS replay A9.nothing STDERR "no graded test 'A9.nothing'")
