include(Catch)

# One executable per area; catch_discover_tests gives every test case its own process,
# so a crash fails one test, not the run.
function(dgp_add_test name)
  add_executable(${name} test_main.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE dgp_mesh Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE DGP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

dgp_add_test(mesh_core_test mesh_core_test.cpp)
dgp_add_test(builder_test builder_test.cpp)
dgp_add_test(validate_test validate_test.cpp)
dgp_add_test(io_test io_test.cpp)
dgp_add_test(primitives_test primitives_test.cpp)
dgp_add_test(geometry_test geometry_test.cpp)
dgp_add_test(journal_test journal_test.cpp)
target_link_libraries(journal_test PRIVATE dgp_journal)
