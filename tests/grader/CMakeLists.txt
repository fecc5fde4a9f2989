# Grader tests, one file per room (see src/grader/CMakeLists.txt).
include(${CMAKE_CURRENT_SOURCE_DIR}/sandbox.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/reference_ops.cmake OPTIONAL)
