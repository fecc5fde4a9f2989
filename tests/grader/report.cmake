# Tests of the grader's reports and batch grading, and the broken-variants check.
if(NOT TARGET dgp_grader_report)
  return()
endif()

# The report formats are pure functions of a GradeReport: hand-built reports, no grader.
find_package(EXPAT REQUIRED)  # a real XML parser checks the JUnit output
dgp_add_test(report_test report_table_test.cpp report_json_test.cpp report_junit_test.cpp
             report_csv_test.cpp report_text_test.cpp)
target_link_libraries(report_test PRIVATE dgp_grader_report nlohmann_json::nlohmann_json
                      EXPAT::EXPAT)

# Batch grading with a stand-in for grade(): ordering, threads, error rows.
if(TARGET dgp_grader_batch)
  dgp_add_test(grade_all_test grade_all_test.cpp)
  target_link_libraries(grade_all_test PRIVATE dgp_grader_batch nlohmann_json::nlohmann_json)
endif()

# The deliberately broken reference variants (instructor tree only: the student release has
# no variants/, they quote the reference): variants/build.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/variants/build.cmake OPTIONAL)

# dgp grade-all end to end, with the real grader and intake (the stubs, a zip, a broken
# submission).
if(TARGET dgp_grader_batch AND TARGET dgp_grader_sandbox)
  add_test(NAME "grade_all_cli: a folder of submissions into a gradebook"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grade_all_cli
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/grade_all_cli.cmake)
  set_tests_properties("grade_all_cli: a folder of submissions into a gradebook"
                       PROPERTIES LABELS grader)
endif()

# Student text (folder names, exception messages) cannot forge the terminal report or the
# gradebook: hostile/forged_report.cmake.
if(TARGET dgp_grader_batch AND TARGET dgp_grader_sandbox)
  add_test(NAME "hostile: student text cannot forge the reports"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/forged_report
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/hostile/forged_report.cmake)
  set_tests_properties("hostile: student text cannot forge the reports" PROPERTIES LABELS grader)
endif()
