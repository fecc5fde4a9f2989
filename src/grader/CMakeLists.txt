# The autograder (DESIGN.md "Grader"), in three rooms, each its own file:
#   sandbox.cmake  dgp_grader_sandbox: the sandbox and submission intake
#   core.cmake     dgp_grader_protocol (runner <-> judge files), the untrusted dgp-runner,
#                  and dgp_grader: the trusted catalog, judge and expected results
#   report.cmake   dgp_grader_report (table, results.json, JUnit, CSV) and
#                  dgp_grader_batch (grade-all)
include(${CMAKE_CURRENT_SOURCE_DIR}/sandbox.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake OPTIONAL)

# nlohmann/json, precompiled once per build for the grader's libraries: most of their files
# read or write the protocol's JSON (part.h, protocol.h). Not for the sandbox (half its
# files never see JSON) nor for any track side (a submission is compiled without it).
if(TARGET dgp_grader_protocol)
  add_library(dgp_json_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/json_pch.cpp)
  target_link_libraries(dgp_json_pch PRIVATE dgp_options nlohmann_json::nlohmann_json)
  target_precompile_headers(dgp_json_pch PRIVATE <nlohmann/json.hpp>)
  foreach(target dgp_grader_protocol dgp_grader_runner dgp_grader dgp_grader_report
                 dgp_grader_batch)
    if(TARGET ${target})
      target_precompile_headers(${target} REUSE_FROM dgp_json_pch)
    endif()
  endforeach()
endif()
