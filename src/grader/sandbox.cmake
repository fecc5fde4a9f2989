# dgp_grader_sandbox: runs untrusted commands in a sandbox (sandbox.h) and turns a student
# submission into a runner executable (submission.h).
add_library(dgp_grader_sandbox
  sandbox.cpp
  sandbox_launch.cpp
  sandbox_method.cpp
  submission.cpp
  submission_intake.cpp
  submission_compile.cpp
  submission_reads.cpp
  symbols.cpp
  object_file.cpp
)
target_include_directories(dgp_grader_sandbox PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dgp_grader_sandbox PUBLIC dgp_options PRIVATE nlohmann_json::nlohmann_json)
# A sanitized runner cannot live under an address-space limit (ASan reserves terabytes of
# shadow); the sandbox then caps memory through ASAN_OPTIONS instead.
target_compile_definitions(dgp_grader_sandbox PRIVATE
  $<$<BOOL:${DGP_SANITIZE}>:DGP_SANITIZED_BUILD>)

# The submission build's recipe, written into the build dir once every target exists
# (the runner's targets come from core.cmake, included after this file): the manifest
# (dgp_student's sources), the compiler and its flags as dgp_student is compiled, and the
# link inputs of dgp-runner in order, with dgp_student's objects replaced by the student's.
function(dgp_runner_link_closure target)
  get_property(visited GLOBAL PROPERTY dgp_link_visited)
  if(target IN_LIST visited)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY dgp_link_visited ${target})
  get_target_property(type ${target} TYPE)
  set(deps "")
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(more ${target} ${property})
    if(more AND NOT (property STREQUAL "LINK_LIBRARIES" AND type STREQUAL "INTERFACE_LIBRARY"))
      list(APPEND deps ${more})
    endif()
  endforeach()
  foreach(dep IN LISTS deps)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
    if(TARGET ${dep})
      dgp_runner_link_closure(${dep})
    elseif(dep MATCHES "^-" OR dep MATCHES "^/")
      set_property(GLOBAL APPEND PROPERTY dgp_link_items "${dep}")
    endif()
  endforeach()
  # Post-order: a target is listed after its dependencies; the list is reversed below.
  if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "SHARED_LIBRARY" OR
     type STREQUAL "UNKNOWN_LIBRARY")
    set_property(GLOBAL APPEND PROPERTY dgp_link_items "$<TARGET_LINKER_FILE:${target}>")
  elseif(type STREQUAL "OBJECT_LIBRARY" AND NOT target STREQUAL "dgp_student")
    set_property(GLOBAL APPEND PROPERTY dgp_link_items "$<TARGET_OBJECTS:${target}>")
  endif()
endfunction()

function(dgp_write_submission_config)
  if(NOT TARGET dgp-runner OR NOT TARGET dgp_runner_main)
    return()
  endif()
  set_property(GLOBAL PROPERTY dgp_link_visited dgp-runner dgp_runner_main)
  set_property(GLOBAL PROPERTY dgp_link_items "")
  get_target_property(runner_libraries dgp-runner LINK_LIBRARIES)
  foreach(dep IN LISTS runner_libraries)
    if(TARGET ${dep})
      dgp_runner_link_closure(${dep})
    endif()
  endforeach()
  get_property(items GLOBAL PROPERTY dgp_link_items)
  list(REVERSE items)
  list(REMOVE_DUPLICATES items)
  set(manifest "")
  get_target_property(student_sources dgp_student SOURCES)
  foreach(source IN LISTS student_sources)
    if(NOT source MATCHES "track_side\\.cpp$")
      file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${source})
      list(APPEND manifest "\"${relative}\"")
    endif()
  endforeach()
  list(JOIN manifest "," manifest)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  separate_arguments(cxx_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config}}")
  separate_arguments(link_flags UNIX_COMMAND "${CMAKE_EXE_LINKER_FLAGS}")
  set(q "\"")
  set(sep "\"$<COMMA>\"")
  set(student dgp_student)
  # The reference's local operations, for the submission's <build>/dgp-runner-reference-ops
  # (core.cmake); none in the student release.
  set(reference_ops "")
  if(TARGET dgp_reference_local_ops)
    set(reference_ops "${q}$<JOIN:$<TARGET_OBJECTS:dgp_reference_local_ops>,${sep}>${q}")
  endif()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/submission_config.json CONTENT
"{
  ${q}source_dir${q}: ${q}${PROJECT_SOURCE_DIR}${q},
  ${q}compiler${q}: ${q}${CMAKE_CXX_COMPILER}${q},
  ${q}manifest${q}: [${manifest}],
  ${q}cxx_flags${q}: [${q}$<JOIN:${cxx_flags};${CMAKE_CXX20_STANDARD_COMPILE_OPTION},${sep}>${q}],
  ${q}include_dirs${q}: [${q}$<JOIN:$<TARGET_PROPERTY:${student},INCLUDE_DIRECTORIES>,${sep}>${q}],
  ${q}system_include_dirs${q}: [${q}$<JOIN:${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES},${sep}>${q}],
  ${q}definitions${q}: [${q}$<JOIN:$<TARGET_PROPERTY:${student},COMPILE_DEFINITIONS>,${sep}>${q}],
  ${q}options${q}: [${q}$<JOIN:$<TARGET_PROPERTY:${student},COMPILE_OPTIONS>,${sep}>${q}],
  ${q}student_objects${q}: [${q}$<JOIN:$<TARGET_OBJECTS:${student}>,${sep}>${q}],
  ${q}main_objects${q}: [${q}$<JOIN:$<TARGET_OBJECTS:dgp_runner_main>,${sep}>${q}],
  ${q}reference_local_ops_objects${q}: [${reference_ops}],
  ${q}link_flags${q}: [${q}$<JOIN:${link_flags};$<TARGET_PROPERTY:dgp-runner,LINK_OPTIONS>,${sep}>${q}],
  ${q}link_inputs${q}: [${q}$<JOIN:${items},${sep}>${q}]
}
")
endfunction()
cmake_language(DEFER CALL dgp_write_submission_config)
target_compile_definitions(dgp_grader_sandbox PRIVATE
  DGP_SUBMISSION_CONFIG="${CMAKE_CURRENT_BINARY_DIR}/submission_config.json")
