add_executable(dgp_tests test_main.cpp mesh_core_test.cpp)
target_link_libraries(dgp_tests PRIVATE dgp_mesh Catch2::Catch2)
include(Catch)
catch_discover_tests(dgp_tests)
