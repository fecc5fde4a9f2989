set(DGP_DEFAULT_TRACK "student" CACHE STRING "Track that tests and dgp use by default (student|reference)")
set_property(CACHE DGP_DEFAULT_TRACK PROPERTY STRINGS student reference)
if(NOT DGP_DEFAULT_TRACK MATCHES "^(student|reference)$")
  message(FATAL_ERROR "DGP_DEFAULT_TRACK must be student or reference (got '${DGP_DEFAULT_TRACK}')")
endif()

add_library(dgp_assignment track.cpp ops.cpp options.cpp functions.cpp)
target_link_libraries(dgp_assignment PUBLIC dgp_mesh dgp_journal)
target_compile_definitions(dgp_assignment PRIVATE DGP_DEFAULT_TRACK="${DGP_DEFAULT_TRACK}")

# dgp_track_side(name sources...): one side of the assignment (student/ or reference/) as
# an OBJECT library. Its objects, including the registrar compiled from track_side.cpp,
# go whole into every target that links it, so the side's table is always registered.
# Every source sees track.h (forced include), so a definition whose signature differs from
# its declared type fails to compile even if the file forgot the include.
function(dgp_track_side name)
  add_library(dgp_${name} OBJECT ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/track_side.cpp)
  target_compile_definitions(dgp_${name} PRIVATE DGP_TRACK_SIDE=${name})
  target_compile_options(dgp_${name} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/track.h)
  target_link_libraries(dgp_${name} PUBLIC dgp_assignment)
endfunction()

set(dgp_student_sources ${PROJECT_SOURCE_DIR}/student/local_ops.cpp
                        ${PROJECT_SOURCE_DIR}/student/queries.cpp
                        ${PROJECT_SOURCE_DIR}/student/subdivision.cpp)
dgp_track_side(student ${dgp_student_sources})
# Student code: a vector index out of range aborts with a message (it is also how
# submissions are compiled, submission_config.json), and a warning in a half-written
# function stays a warning. A source option comes after the framework's -Werror.
target_compile_definitions(dgp_student PRIVATE _GLIBCXX_ASSERTIONS)
set_property(SOURCE ${dgp_student_sources} APPEND PROPERTY COMPILE_OPTIONS -Wno-error)

# The student release has no reference/: that side is then simply absent.
if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/reference)
  dgp_track_side(reference
    ${PROJECT_SOURCE_DIR}/reference/flip.cpp
    ${PROJECT_SOURCE_DIR}/reference/split.cpp
    ${PROJECT_SOURCE_DIR}/reference/collapse.cpp
    ${PROJECT_SOURCE_DIR}/reference/faces.cpp
    ${PROJECT_SOURCE_DIR}/reference/collapse_face.cpp
    ${PROJECT_SOURCE_DIR}/reference/extra.cpp
    ${PROJECT_SOURCE_DIR}/reference/helpers.cpp
    ${PROJECT_SOURCE_DIR}/reference/queries.cpp
    ${PROJECT_SOURCE_DIR}/reference/queries_bvh.cpp
    ${PROJECT_SOURCE_DIR}/reference/subdivision.cpp
  )
endif()
