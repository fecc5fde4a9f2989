add_executable(dgp
  main.cpp
  cli_common.cpp
  cmd_info.cpp
  cmd_validate.cpp
  cmd_convert.cpp
  cmd_primitive.cpp
  cmd_apply.cpp
)
target_link_libraries(dgp PRIVATE dgp_mesh dgp_assignment dgp_student CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# The instructor's tree also has the reference side; the student release does not.
if(TARGET dgp_reference)
  target_link_libraries(dgp PRIVATE dgp_reference)
endif()

# The cross-check subcommand exists when its library is built (it needs the reference side,
# linked above).
if(TARGET dgp_crosscheck)
  target_sources(dgp PRIVATE cmd_crosscheck.cpp)
  target_link_libraries(dgp PRIVATE dgp_crosscheck)
  target_compile_definitions(dgp PRIVATE DGP_HAVE_CROSSCHECK)
endif()
