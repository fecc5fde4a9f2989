# The reference-vs-OpenMesh cross-check. It calls the reference through reference_track(),
# so a program using it must also link dgp_reference (an object library, linked whole
# into the final program, not into this archive).
add_library(dgp_crosscheck
  bridge.cpp
  face_sets.cpp
  rebuild.cpp
  local_ops_check.cpp
  subdivision_check.cpp
)
target_include_directories(dgp_crosscheck PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dgp_crosscheck PUBLIC dgp_assignment OpenMeshCore PRIVATE dgp_query)
