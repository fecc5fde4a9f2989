# dgp release student. The test "release of this tree" is CI's check of the release
# (deliverable 7): the leak checks and a graded stub run on a release of the current tree,
# without building it. The full check (./lab and ./lab test in a copy: two more full
# builds) is `dgp release student --out DIR --full-check`, run by hand before publishing.
dgp_add_test(student_release_test ${CMAKE_CURRENT_SOURCE_DIR}/student_release_test.cpp
             ${CMAKE_CURRENT_SOURCE_DIR}/release_commit_test.cpp)
target_link_libraries(student_release_test PRIVATE dgp_release dgp_grader)
target_include_directories(student_release_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(student_release_test PRIVATE DGP_PATH="$<TARGET_FILE:dgp>"
                           DGP_CXX="${CMAKE_CXX_COMPILER}")
add_dependencies(student_release_test dgp)

# Bad input through the command: exit 2 and a clear message, nothing written.
function(dgp_release_cli_test name code stderr)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME "release student: ${name}"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DARGS=${args} -DCODE=${code}
                   -DSTDERR=${stderr} -P ${PROJECT_SOURCE_DIR}/tests/cli/check_dgp.cmake)
endfunction()
set(release_out ${CMAKE_CURRENT_BINARY_DIR}/never-written)
dgp_release_cli_test("a non-empty --out is refused" 2 "exists and is not empty.*--force"
                     release student --out ${CMAKE_CURRENT_BINARY_DIR})
dgp_release_cli_test("a folder of the tree is refused, even with --force" 2
                     "is a folder of the instructor's tree"
                     release student --out ${CMAKE_CURRENT_SOURCE_DIR} --force)
dgp_release_cli_test("an unknown assignment is refused" 2 "unknown assignment 'A42' \\(the parts are A1"
                     release student --out ${release_out} --assignments A1,A42)
dgp_release_cli_test("an unknown --others is refused" 2 "others"
                     release student --out ${release_out} --others maybe)
