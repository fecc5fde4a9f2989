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

  # dgp validate --self-intersections and dgp compare's intersection line.
  set(fan tests/query/data/fan_crossing.obj)
  dgp_cli_test("validate --self-intersections names the pair" CODE 1
               ARGS validate ${fan} --self-intersections
               STDOUT "^${fan}: faces 0 and 2 intersect at \\(0.5, 0.5, 0\\)\n${fan}: self-intersecting \\(1 face pair; 5 vertices")
  dgp_cli_test("validate --self-intersections none" CODE 0
               ARGS validate scenes/nefertiti.off --self-intersections
               STDOUT "^scenes/nefertiti.off: valid \\(299 vertices, 860 edges, 562 faces\\), no self-intersections\n$")
  string(REPEAT "scenes/cow.off: faces [0-9]+ and [0-9]+ intersect at [^\n]*\n" 10 ten_pairs)
  dgp_cli_test("validate --self-intersections lists the first ten" CODE 1
               ARGS validate scenes/cow.off --self-intersections
               STDOUT "^${ten_pairs}scenes/cow.off: [.][.][.] and [0-9]+ more")
  dgp_cli_test("validate --self-intersections --max 1" CODE 1
               ARGS validate scenes/cow.off --self-intersections --max 1
               STDOUT "^[^\n]*intersect at [^\n]*\n[^\n]*[.][.][.] and [0-9]+ more")
  dgp_cli_test("validate --json needs --self-intersections" CODE 2
               ARGS validate scenes/cow.off --json STDERR_LINES 1)
  dgp_cli_test("validate --self-intersections non-finite" CODE 2
               ARGS validate ${bad}/nan.obj --self-intersections STDERR_LINES 1)
  dgp_cli_test("validate --self-intersections no faces" CODE 0
               ARGS validate tests/query/data/no_faces.off --self-intersections --allow-isolated
               STDOUT "no self-intersections")
  dgp_cli_test("compare reports an intersection" CODE 0
               ARGS compare --samples 100 ${fan} ${fan}
               STDOUT "\nintersect: yes: 9 face pairs, e[.]g[.] face 0 of A and face 0 of B")
  add_test(NAME "cli: validate --self-intersections --json"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/query/validate_self_json.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: validate --self-intersections --json" PROPERTIES LABELS cli)
  if(TARGET dgp_crosscheck)
    dgp_cli_test("crosscheck subdivision reports self-intersections" CODE 0
                 ARGS crosscheck subdivision scenes/nefertiti.off --scheme loop
                 STDOUT "agree [^\n]*; self-intersecting face pairs: input 0, ours 0\\)\n$")
    dgp_cli_test("crosscheck local-ops reports self-intersections" CODE 0
                 ARGS crosscheck local-ops scenes/nefertiti.off --ops 200
                 STDOUT "local ops agree: [^\n]*; self-intersecting face pairs: input 0, ours [0-9]+\n$")
    dgp_cli_test("crosscheck subdivision counts the input's self-intersections" CODE 0
                 ARGS crosscheck subdivision ${fan} --scheme loop
                 STDOUT "agree [^\n]*; self-intersecting face pairs: input 1, ours [0-9]+\\)\n$")
  endif()
endif()

# Exact predicates, the triangle-triangle test, mesh self-intersection (GMP: the predicates'
# tests compare with an independent exact evaluation in rationals).
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
dgp_add_test(intersection_test query/predicates_test.cpp query/triangle_intersection_test.cpp
             query/self_intersection_test.cpp)
target_link_libraries(intersection_test PRIVATE dgp_query PkgConfig::GMPXX)
