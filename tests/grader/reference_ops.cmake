# Prerequisite independence (issue 12 §2.4): the runner on the reference's local operations
# (src/grader/core.cmake dgp-runner-reference-ops) and the submissions' copy of it.
# Instructor tree only: the student release has no reference to link.
if(NOT TARGET dgp-runner-reference-ops OR NOT TARGET dgp_grader_sandbox)
  return()
endif()

dgp_add_test(reference_ops_test ${CMAKE_CURRENT_SOURCE_DIR}/reference_ops_test.cpp)
target_link_libraries(reference_ops_test PRIVATE dgp_grader dgp_grader_sandbox)
target_compile_definitions(reference_ops_test PRIVATE
  DGP_HOSTILE_DIR="$<TARGET_FILE_DIR:dgp_hostile_crash>")
add_dependencies(reference_ops_test dgp-runner dgp-runner-reference-ops)

# What each runner holds, read from its symbol table: the companion holds the reference's
# local operations and nothing else of the reference; dgp-runner no reference at all.
add_test(NAME "grader: the reference-ops runner holds the reference's local operations only"
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                 -DRUNNER=$<TARGET_FILE:dgp-runner>
                 -DREFERENCE_OPS_RUNNER=$<TARGET_FILE:dgp-runner-reference-ops>
                 "-DLOCAL_OPS_OBJECTS=$<JOIN:$<TARGET_OBJECTS:dgp_reference_local_ops>,|>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_ops_symbols.cmake)
set_tests_properties("grader: the reference-ops runner holds the reference's local operations only"
                     PROPERTIES LABELS grader)

# The registrar alone, linked as the reference-ops runner is.
dgp_add_test(reference_ops_track_test ${CMAKE_CURRENT_SOURCE_DIR}/reference_ops_track_test.cpp)
target_link_libraries(reference_ops_track_test PRIVATE dgp_grader_runner dgp_student
                      dgp_reference_local_ops)
