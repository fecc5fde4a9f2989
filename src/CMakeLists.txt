add_library(dgp_mesh
  mesh/mesh.cpp
  mesh/gc.cpp
)
target_include_directories(dgp_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dgp_mesh PUBLIC glm::glm dgp_options PRIVATE tinyobjloader::tinyobjloader_double)

add_subdirectory(cli)
