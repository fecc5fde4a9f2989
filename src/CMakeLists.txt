add_library(dgp_mesh
  mesh/mesh.cpp
  mesh/gc.cpp
  mesh/soup.cpp
  mesh/big_array.cpp
  mesh/builder.cpp
  mesh/builder_checks.cpp
  mesh/builder_messages.cpp
  mesh/validate.cpp
  mesh/validate_local.cpp
  mesh/validate_checks.cpp
  mesh/validate_fast.cpp
  mesh/describe.cpp
  mesh/io.cpp
  mesh/io_fast.cpp
  mesh/io_write.cpp
  mesh/obj.cpp
  mesh/off.cpp
  mesh/ply.cpp
  mesh/ply_header.cpp
  mesh/primitives.cpp
  mesh/primitives_catalog.cpp
  mesh/geometry.cpp
  mesh/quality.cpp
  mesh/compare.cpp
)
target_include_directories(dgp_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dgp_mesh PUBLIC glm::glm dgp_options PRIVATE tinyobjloader::tinyobjloader_double)

add_subdirectory(query)
add_subdirectory(journal)
add_subdirectory(assignment)
# The cross-check needs the reference side, absent from the student release.
if(DGP_BUILD_CROSSCHECK AND TARGET dgp_reference)
  add_subdirectory(crosscheck)
endif()
add_subdirectory(grader)
# The instructor's releases: they need the grader and the reference (not in a student tree).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/release/CMakeLists.txt AND TARGET dgp_grader
   AND TARGET dgp_grader_sandbox
   AND TARGET dgp_reference)
  add_subdirectory(release)
endif()
add_subdirectory(cli)
