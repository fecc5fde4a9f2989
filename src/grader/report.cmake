# Reports and batch grading (DESIGN.md "Grader"): pure functions of a GradeReport
# (results.h, implemented in dgp_grader's results.cpp, hence the link to dgp_grader).
if(NOT TARGET dgp_grader)
  return()
endif()

add_library(dgp_grader_report STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/report_table.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_junit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_io.cpp
)
target_link_libraries(dgp_grader_report PUBLIC dgp_grader PRIVATE nlohmann_json::nlohmann_json)

# dgp grade-all: a folder of submissions graded in parallel into a gradebook.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grade_all.cpp)
  add_library(dgp_grader_batch STATIC ${CMAKE_CURRENT_SOURCE_DIR}/grade_all.cpp)
  find_package(Threads REQUIRED)
  target_link_libraries(dgp_grader_batch PUBLIC dgp_grader dgp_grader_report PRIVATE Threads::Threads)
endif()
