add_executable(dgp
  main.cpp
  cli_common.cpp
  cmd_info.cpp
  cmd_validate.cpp
  cmd_convert.cpp
  cmd_primitive.cpp
)
target_link_libraries(dgp PRIVATE dgp_mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
