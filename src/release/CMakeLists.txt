# dgp_release: the instructor's `dgp release student|autograder` (src/cli/cmd_release.cpp).
# Every .cpp here belongs to it, so a new piece of the release joins without a list.
file(GLOB dgp_release_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dgp_release ${dgp_release_sources})
target_include_directories(dgp_release PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dgp_release PUBLIC dgp_assignment PRIVATE dgp_grader dgp_grader_sandbox
                      nlohmann_json::nlohmann_json)
# The tree a release is made from: the one this dgp was built from (its catalog's).
target_compile_definitions(dgp_release PRIVATE DGP_RELEASE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
