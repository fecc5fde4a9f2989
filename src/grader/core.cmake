# The grader's core (DESIGN.md "Grader"): the runner <-> judge protocol, the untrusted
# runner, and the trusted judge (catalog, generators, judging, expected results, grade()).

# The grader's parts (part.h): the list is DGP_GRADER_PARTS in parts/parts.h, and a part P's
# sources are parts/P.cpp and parts/P_*.cpp. P_run*.cpp and P_protocol*.cpp are the runner's
# side (what a task carries and how it runs), every other one the judge's (its tests, its
# verdicts, its replay). A source of no listed part is an error.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/parts/parts.h dgp_grader_parts_header)
string(REGEX MATCHALL "\n *X\\([a-z0-9_]+\\)" dgp_grader_part_entries "${dgp_grader_parts_header}")
set(dgp_grader_parts)
foreach(entry IN LISTS dgp_grader_part_entries)
  string(REGEX REPLACE "^\n *X\\(([a-z0-9_]+)\\)$" "\\1" part "${entry}")
  list(APPEND dgp_grader_parts ${part})
endforeach()
set_property(GLOBAL PROPERTY DGP_GRADER_PARTS ${dgp_grader_parts})  # for tests/grader
file(GLOB dgp_grader_part_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parts/*.cpp)
set(dgp_grader_part_runners)
set(dgp_grader_part_judges)
foreach(source IN LISTS dgp_grader_part_sources)
  get_filename_component(name ${source} NAME_WE)
  set(owner)
  foreach(part IN LISTS dgp_grader_parts)
    if(name STREQUAL part OR name MATCHES "^${part}_")
      set(owner ${part})
    endif()
  endforeach()
  if(NOT owner)
    message(FATAL_ERROR "src/grader/parts/${name}.cpp belongs to no grader part "
                        "(DGP_GRADER_PARTS in parts/parts.h: ${dgp_grader_parts})")
  endif()
  if(name MATCHES "^${owner}_(run|protocol)")
    list(APPEND dgp_grader_part_runners ${source})
  else()
    list(APPEND dgp_grader_part_judges ${source})
  endif()
endforeach()

# Task and result files, and the raw mesh dump: shared by the runner and the judge.
add_library(dgp_grader_protocol STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/protocol.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/raw_dump.cpp
)
target_include_directories(dgp_grader_protocol PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dgp_grader_protocol PUBLIC dgp_mesh nlohmann_json::nlohmann_json)

# The runner's logic: reads a task, runs a track's functions on it, writes the result.
# It holds no expected output; which track it calls is chosen by name at run time.
add_library(dgp_grader_runner STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/part.cpp
  ${dgp_grader_part_runners}
)
target_link_libraries(dgp_grader_runner PUBLIC dgp_grader_protocol dgp_assignment)

# The runner's seccomp filter (runner_filter.cpp); on dgp_grader_runner so that the
# submission recipe (sandbox.cmake) links libseccomp too.
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)
target_link_libraries(dgp_grader_runner PUBLIC PkgConfig::SECCOMP)

# main() and the seccomp filter's constructor, alone so that submission runners
# (submission.h) link them with the student's objects.
add_library(dgp_runner_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/runner_main.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/runner_filter.cpp)
target_link_libraries(dgp_runner_main PUBLIC dgp_grader_runner)

# The student's runner links no reference code at all (issue 10 §1): nothing a submission
# can reach by name, address or registry. The reference has its own runner, for
# `dgp grade --track reference` and the judge's reference timings.
add_executable(dgp-runner $<TARGET_OBJECTS:dgp_runner_main>)
target_link_libraries(dgp-runner PRIVATE dgp_grader_runner dgp_student)
if(TARGET dgp_reference)
  add_executable(dgp-reference-runner $<TARGET_OBJECTS:dgp_runner_main>)
  target_link_libraries(dgp-reference-runner PRIVATE dgp_grader_runner dgp_reference)
endif()
# Prerequisite independence: the student's runner plus the reference's local operations and
# nothing else of the reference, for the tests that grade a student's algorithm on them
# (TestCase::local_ops_track); grade.cpp finds it as <runner>-reference-ops.
if(TARGET dgp_reference_local_ops)
  add_executable(dgp-runner-reference-ops $<TARGET_OBJECTS:dgp_runner_main>)
  target_link_libraries(dgp-runner-reference-ops PRIVATE dgp_grader_runner dgp_student
                        dgp_reference_local_ops)
endif()

# The trusted judge. The hidden tests live under reference/grading, absent from the
# student release; there the visible tests are judged against tests/expected.
add_library(dgp_grader STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/results.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/catalog.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/part_graders.cpp
  ${dgp_grader_part_judges}
  ${CMAKE_CURRENT_SOURCE_DIR}/generators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/expected.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/launch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/grade.cpp
)
target_link_libraries(dgp_grader PUBLIC dgp_grader_protocol dgp_grader_runner
                      PRIVATE dgp_query nlohmann_json::nlohmann_json)
target_compile_definitions(dgp_grader PRIVATE
  DGP_RUNNER_PATH="$<TARGET_FILE:dgp-runner>"
  DGP_EXPECTED_DIR="${PROJECT_SOURCE_DIR}/tests/expected"
  DGP_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_dependencies(dgp_grader dgp-runner)
# A student release of some parts only lists them in released_assignments.txt (written by
# the release): its catalog holds only their tests. Without the file, every part's.
set(dgp_released_file ${CMAKE_CURRENT_SOURCE_DIR}/released_assignments.txt)
if(EXISTS ${dgp_released_file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dgp_released_file})
  file(STRINGS ${dgp_released_file} dgp_released REGEX "^[^#]")
  list(JOIN dgp_released "," dgp_released)
  target_compile_definitions(dgp_grader PRIVATE DGP_RELEASED_ASSIGNMENTS="${dgp_released}")
endif()
if(TARGET dgp-runner-reference-ops)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_REFERENCE_OPS_RUNNER)
  add_dependencies(dgp_grader dgp-runner-reference-ops)
endif()
if(TARGET dgp-reference-runner)
  target_compile_definitions(dgp_grader PRIVATE
    DGP_REFERENCE_RUNNER_PATH="$<TARGET_FILE:dgp-reference-runner>")
  add_dependencies(dgp_grader dgp-reference-runner)
endif()
if(TARGET dgp_grader_sandbox)
  target_link_libraries(dgp_grader PUBLIC dgp_grader_sandbox)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_SANDBOX)
endif()
# Hidden tests, by name: reference/grading/P_hidden.cpp for every part P of the list.
# The student release has no reference/ folder, and so no hidden tests; in the
# instructor's tree a part without its file is a mistake.
if(EXISTS ${PROJECT_SOURCE_DIR}/reference)
  set(dgp_grader_hidden)
  foreach(part IN LISTS dgp_grader_parts)
    set(hidden ${PROJECT_SOURCE_DIR}/reference/grading/${part}_hidden.cpp)
    if(NOT EXISTS ${hidden})
      message(FATAL_ERROR "grader part ${part} (parts/parts.h) has no hidden tests: "
                          "reference/grading/${part}_hidden.cpp is missing")
    endif()
    list(APPEND dgp_grader_hidden ${hidden})
  endforeach()
  target_sources(dgp_grader PRIVATE ${dgp_grader_hidden})
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_HIDDEN_TESTS)
endif()
if(TARGET dgp_reference AND EXISTS ${PROJECT_SOURCE_DIR}/reference/grading/refusal_rules.cpp)
  target_sources(dgp_grader PRIVATE ${PROJECT_SOURCE_DIR}/reference/grading/refusal_rules.cpp)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_REFUSAL_CLASSIFIER)
endif()
