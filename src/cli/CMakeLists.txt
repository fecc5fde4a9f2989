add_executable(dgp main.cpp)
target_link_libraries(dgp PRIVATE dgp_mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
