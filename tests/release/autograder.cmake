# dgp release autograder (src/release/autograder*.cpp): the Gradescope bundle graded in a
# simulated Gradescope layout (autograder_gradescope.cmake). Instructor tree only.
if(NOT TARGET dgp_release OR NOT TARGET dgp_reference)
  return()
endif()
# CI: setup.sh's build step runs on this tree, already built (label release).
add_test(NAME "release: the Gradescope bundle grades four submissions"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/autograder
                 -P ${CMAKE_CURRENT_LIST_DIR}/autograder_gradescope.cmake)
set_tests_properties("release: the Gradescope bundle grades four submissions" PROPERTIES
                     LABELS release TIMEOUT 300)
# Opt-in (label release_full, not in CI: a second, release-mode build of the framework):
# setup.sh builds the unpacked bundle itself and that judge grades.
add_test(NAME "release: the Gradescope bundle builds and grades on its own"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DFULL=ON -DWORK=${CMAKE_CURRENT_BINARY_DIR}/autograder_full
                 -P ${CMAKE_CURRENT_LIST_DIR}/autograder_gradescope.cmake)
set_tests_properties("release: the Gradescope bundle builds and grades on its own" PROPERTIES
                     LABELS release_full TIMEOUT 3600)
