# The instructor's releases (src/release/). Each release has its own file here.
include(${CMAKE_CURRENT_SOURCE_DIR}/student.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/autograder.cmake OPTIONAL)
