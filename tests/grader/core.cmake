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
               ${CMAKE_CURRENT_SOURCE_DIR}/grade_test.cpp)
  target_link_libraries(grader_core_test PRIVATE dgp_grader dgp_reference dgp_student)
  target_compile_definitions(grader_core_test PRIVATE DGP_RUNNER_PATH="$<TARGET_FILE:dgp-runner>")
  add_dependencies(grader_core_test dgp-runner)
  # Each part P's tests, by name: parts/P_test.cpp and parts/P_*_test.cpp make grader_P_test
  # (its catalog entries, payloads, grade() and judge), and parts/P.cmake, if any, its CLI tests.
  get_property(dgp_grader_parts GLOBAL PROPERTY DGP_GRADER_PARTS)
  foreach(part IN LISTS dgp_grader_parts)
    file(GLOB part_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parts/${part}_test.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/parts/${part}_*_test.cpp)
    if(NOT part_tests)
      continue()
    endif()
    dgp_add_test(grader_${part}_test ${part_tests})
    target_link_libraries(grader_${part}_test PRIVATE dgp_grader dgp_reference dgp_student)
    add_dependencies(grader_${part}_test dgp-runner dgp-reference-runner)
  endforeach()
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
endif()
dgp_grader_cli_test("replay unknown test" CODE 2 ARGS replay A9.nothing STDERR "no graded test 'A9.nothing'")
# A part's `dgp replay` through the binary, in the instructor's tree (the reference is
# linked): `on_reference` passes there, and `on_stubs` fails with STDOUT_STUBS. Output goes
# to <work>/replay-<part>.
function(dgp_grader_replay_tests part)
  cmake_parse_arguments(T "" "ON_REFERENCE;STDOUT_REFERENCE;ON_STUBS;STDOUT_STUBS" "" ${ARGN})
  if(NOT TARGET dgp_reference)
    return()
  endif()
  dgp_grader_cli_test("replay an ${part} test on the reference" CODE 0
                      ARGS replay ${T_ON_REFERENCE} --track reference -o ${grader_work}/replay-${part}
                      STDOUT "${T_STDOUT_REFERENCE}")
  dgp_grader_cli_test("replay an ${part} test on the stubs" CODE 1
                      ARGS replay ${T_ON_STUBS} -o ${grader_work}/replay-${part}
                      STDOUT "${T_STDOUT_STUBS}")
endfunction()
# Each part's CLI tests (dgp replay of its tests, ...): parts/P.cmake.
get_property(dgp_grader_parts GLOBAL PROPERTY DGP_GRADER_PARTS)
foreach(part IN LISTS dgp_grader_parts)
  include(${CMAKE_CURRENT_SOURCE_DIR}/parts/${part}.cmake OPTIONAL)
endforeach()
