# The autograder (DESIGN.md "Grader"), in three rooms, each its own file:
#   sandbox.cmake  dgp_grader_sandbox: the sandbox and submission intake
#   core.cmake     dgp_grader_protocol (runner <-> judge files), the untrusted dgp-runner,
#                  and dgp_grader: the trusted catalog, judge and expected results
#   report.cmake   dgp_grader_report (table, results.json, JUnit, CSV) and
#                  dgp_grader_batch (grade-all)
include(${CMAKE_CURRENT_SOURCE_DIR}/sandbox.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake OPTIONAL)
