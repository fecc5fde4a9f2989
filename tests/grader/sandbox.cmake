# Sandbox and submission-intake tests (src/grader/sandbox.cmake). The hostile programs are
# small helpers launched through run_sandboxed(); they are built without the sanitizers so
# that each misbehaves the same way in every build.
set(dgp_hostile_programs crash spin forkbomb bigalloc flood escape)
set(dgp_hostile_targets "")
foreach(program IN LISTS dgp_hostile_programs)
  add_executable(dgp_hostile_${program} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/${program}.cpp)
  target_compile_options(dgp_hostile_${program} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${DGP_WERROR}>:-Werror>)
  list(APPEND dgp_hostile_targets dgp_hostile_${program})
endforeach()

dgp_add_test(sandbox_test ${CMAKE_CURRENT_SOURCE_DIR}/sandbox_test.cpp
             ${CMAKE_CURRENT_SOURCE_DIR}/sandbox_hostile_test.cpp)
target_link_libraries(sandbox_test PRIVATE dgp_grader_sandbox)
target_compile_definitions(sandbox_test PRIVATE
  DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
add_dependencies(sandbox_test ${dgp_hostile_targets})

dgp_add_test(intake_test ${CMAKE_CURRENT_SOURCE_DIR}/intake_test.cpp)
target_link_libraries(intake_test PRIVATE dgp_grader_sandbox)
target_compile_definitions(intake_test PRIVATE
  DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
# The submission runner links what dgp-runner links: build it first.
if(TARGET dgp-runner)
  add_dependencies(intake_test dgp-runner)
endif()
foreach(method unshare rlimits)
  add_test(NAME "sandbox_test: DGP_SANDBOX=${method} picks the weaker method"
           COMMAND sandbox_test "[sandbox_env]")
  set_tests_properties("sandbox_test: DGP_SANDBOX=${method} picks the weaker method"
                       PROPERTIES ENVIRONMENT "DGP_SANDBOX=${method}")
endforeach()

# Hostile runners attacking the way results come back (hostile/result_attacks.cpp), one
# program per attack, graded by grade() like a runner.
set(dgp_result_attacks symlink fifo hold brackets deep disk leak)
set(dgp_result_attack_targets "")
foreach(attack IN LISTS dgp_result_attacks)
  add_executable(dgp_hostile_result_${attack} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/result_attacks.cpp)
  target_compile_definitions(dgp_hostile_result_${attack} PRIVATE HOSTILE_MODE="${attack}")
  target_compile_options(dgp_hostile_result_${attack} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${DGP_WERROR}>:-Werror>)
  list(APPEND dgp_result_attack_targets dgp_hostile_result_${attack})
endforeach()
add_dependencies(sandbox_test ${dgp_result_attack_targets})

# And one that answers as the reference, then sends a raw dump of random records at the
# size limit: the judge's own work on the worst input (instructor tree: it links the reference).
if(TARGET dgp_grader_runner AND TARGET dgp_reference)
  add_executable(dgp_hostile_result_garbage ${CMAKE_CURRENT_SOURCE_DIR}/hostile/garbage_dump.cpp)
  target_link_libraries(dgp_hostile_result_garbage PRIVATE dgp_grader_runner dgp_reference
                        dgp_student)
  list(APPEND dgp_result_attack_targets dgp_hostile_result_garbage)
endif()

# grade() and grade-all against those runners, in a program of its own so that its memory
# high-water mark is the judge's alone (instructor tree: the reference computes the expected).
if(TARGET dgp_grader AND TARGET dgp_grader_batch AND TARGET dgp_reference)
  dgp_add_test(grade_hostile_test ${CMAKE_CURRENT_SOURCE_DIR}/grade_hostile_test.cpp)
  target_link_libraries(grade_hostile_test PRIVATE dgp_grader dgp_grader_batch dgp_reference
                        dgp_student)
  target_compile_definitions(grade_hostile_test PRIVATE
    DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>" DGP_RUNNER_PATH="$<TARGET_FILE:dgp-runner>")
  add_dependencies(grade_hostile_test ${dgp_result_attack_targets} dgp-runner)
endif()

# Hostile submissions graded end to end (tests/grader/hostile/submissions).
if(TARGET dgp_grader)
  dgp_add_test(hostile_grade_test ${CMAKE_CURRENT_SOURCE_DIR}/hostile_grade_test.cpp)
  target_link_libraries(hostile_grade_test PRIVATE dgp_grader dgp_grader_sandbox)
  target_compile_definitions(hostile_grade_test PRIVATE
    DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
  add_dependencies(hostile_grade_test dgp-runner)
endif()

# What a submission's compile may read (compile_reads_test.cpp): its hostile cases run with
# this machine's sandbox method, and again with each weaker one forced (under rlimits alone
# the compiler can open every file the grader can).
if(TARGET dgp_grader)
  dgp_add_test(compile_reads_test ${CMAKE_CURRENT_SOURCE_DIR}/compile_reads_test.cpp)
  target_link_libraries(compile_reads_test PRIVATE dgp_grader dgp_grader_sandbox)
  target_compile_definitions(compile_reads_test PRIVATE
    DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
  add_dependencies(compile_reads_test dgp-runner)
  # (--name tells the discovery runs apart: Catch names their files by spec and arguments.)
  foreach(method unshare rlimits)
    catch_discover_tests(compile_reads_test TEST_SPEC "[hostile]"
                         EXTRA_ARGS --name "compile_reads_test-${method}"
                         TEST_PREFIX "compile_reads_test (DGP_SANDBOX=${method}): "
                         PROPERTIES ENVIRONMENT "DGP_SANDBOX=${method}")
  endforeach()
endif()

# Hostile A2 submissions (tests/grader/hostile/submissions/a2_*.cpp) graded end to end
# (instructor tree: the reference computes the expected meshes).
if(TARGET dgp_grader AND TARGET dgp_reference)
  dgp_add_test(hostile_a2_test ${CMAKE_CURRENT_SOURCE_DIR}/hostile/a2_hostile_test.cpp)
  target_link_libraries(hostile_a2_test PRIVATE dgp_grader dgp_grader_sandbox dgp_reference
                        dgp_student)
  target_compile_definitions(hostile_a2_test PRIVATE
    DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
  add_dependencies(hostile_a2_test dgp-runner)
endif()
