# The grader's core (DESIGN.md "Grader"): the runner <-> judge protocol, the untrusted
# runner, and the trusted judge (catalog, generators, judging, expected results, grade()).

# Task and result files, and the raw mesh dump: shared by the runner and the judge.
add_library(dgp_grader_protocol STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/protocol.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/query_protocol.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/raw_dump.cpp
)
target_include_directories(dgp_grader_protocol PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dgp_grader_protocol PUBLIC dgp_mesh PRIVATE nlohmann_json::nlohmann_json)

# The runner's logic: reads a task, runs a track's functions on it, writes the result.
# It holds no expected output; which track it calls is chosen by name at run time.
add_library(dgp_grader_runner STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runner_ops.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runner_queries.cpp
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

# The trusted judge. The hidden tests live under reference/grading, absent from the
# student release; there the visible tests are judged against tests/expected.
add_library(dgp_grader STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/results.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/catalog.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/catalog_a1.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/catalog_a6.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/catalog_rounds.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/generators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge_components.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge_queries.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/judge_bvh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/expected.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/refusal_rules.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/replay_step.cpp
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
if(TARGET dgp-reference-runner)
  target_compile_definitions(dgp_grader PRIVATE
    DGP_REFERENCE_RUNNER_PATH="$<TARGET_FILE:dgp-reference-runner>")
  add_dependencies(dgp_grader dgp-reference-runner)
endif()
if(TARGET dgp_grader_sandbox)
  target_link_libraries(dgp_grader PUBLIC dgp_grader_sandbox)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_SANDBOX)
endif()
if(TARGET dgp_reference AND EXISTS ${PROJECT_SOURCE_DIR}/reference/grading/a1_hidden.cpp)
  target_sources(dgp_grader PRIVATE ${PROJECT_SOURCE_DIR}/reference/grading/a1_hidden.cpp)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_HIDDEN_TESTS)
endif()
if(TARGET dgp_reference AND EXISTS ${PROJECT_SOURCE_DIR}/reference/grading/refusal_rules.cpp)
  target_sources(dgp_grader PRIVATE ${PROJECT_SOURCE_DIR}/reference/grading/refusal_rules.cpp)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_REFUSAL_CLASSIFIER)
endif()
if(TARGET dgp_reference AND EXISTS ${PROJECT_SOURCE_DIR}/reference/grading/a6_hidden.cpp)
  target_sources(dgp_grader PRIVATE ${PROJECT_SOURCE_DIR}/reference/grading/a6_hidden.cpp)
  target_compile_definitions(dgp_grader PRIVATE DGP_HAVE_A6_HIDDEN_TESTS)
endif()
