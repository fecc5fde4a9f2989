# Tests of src/query and of assignment A6 (included from tests/CMakeLists.txt; paths are
# relative to tests/).
dgp_add_test(query_test query/closest_point_test.cpp query/bvh_test.cpp query/inside_test.cpp
             query/distance_test.cpp)
target_link_libraries(query_test PRIVATE dgp_query)

# Assignment A6 on one track: the reference in the instructor's tree (and queries_test_student
# on the student's track, which on the stubs must fail every case cleanly), the student's
# track in the release. The framework's queries
# are the test's second opinion.
set(queries_sources query/queries_test.cpp query/queries_intersect_test.cpp)
if(TARGET dgp_reference)
  dgp_add_track_test(queries_test reference ${queries_sources})
  dgp_add_student_track_test(queries_test ${queries_sources})
  target_link_libraries(queries_test_student PRIVATE dgp_query)
else()
  dgp_add_track_test(queries_test student ${queries_sources})
endif()
target_link_libraries(queries_test PRIVATE dgp_query)

# dgp compare (label "cli", through tests/cli/check_dgp.cmake like the other CLI tests).
if(TARGET dgp)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_dgp.cmake)
  set(compare_work ${CMAKE_CURRENT_BINARY_DIR}/query_work)
  set(bad tests/data/bad)
  add_test(NAME "cli: compare --json distances"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DWORK=${compare_work}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/query/compare_json.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: compare --json distances" PROPERTIES LABELS cli)
  dgp_cli_test("compare table" CODE 0 ARGS compare --samples 1000 scenes/nefertiti.off scenes/cow.off
               STDOUT "^A: scenes/nefertiti.off \\(299 vertices.*\n  hausdorff +[0-9.e+-]+\n.*  mean +[0-9.e+-]+\n  rms .*\ntopology\n  vertices +299 +2904\n")
  dgp_cli_test("compare missing B" CODE 2 ARGS compare scenes/cow.off ${bad}/does-not-exist.obj
               STDERR_LINES 1 STDERR "^dgp: error: ${bad}/does-not-exist[.]obj")
  dgp_cli_test("compare non-manifold A" CODE 1 ARGS compare ${bad}/nonmanifold.obj scenes/cow.off
               STDERR_LINES 1 STDERR "nonmanifold[.]obj: non-manifold edge")
  dgp_cli_test("compare --samples 0" CODE 2 ARGS compare --samples 0 scenes/cow.off scenes/cow.off
               STDERR_LINES 1)
  dgp_cli_test("compare without B" CODE 2 ARGS compare scenes/cow.off STDERR_LINES 1)
  dgp_cli_test("help compare" CODE 0 ARGS compare --help STDOUT "Usage: .*dgp compare")
endif()

# Exact predicates, the triangle-triangle test, mesh self-intersection (GMP: the predicates'
# tests compare with an independent exact evaluation in rationals).
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
dgp_add_test(intersection_test query/predicates_test.cpp query/triangle_intersection_test.cpp
             query/self_intersection_test.cpp)
target_link_libraries(intersection_test PRIVATE dgp_query PkgConfig::GMPXX)
