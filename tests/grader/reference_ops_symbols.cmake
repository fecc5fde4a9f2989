cmake_minimum_required(VERSION 3.20)
# Checks what the runners hold, by their symbol tables (nm -C):
# - REFERENCE_OPS_RUNNER defines each local operation of the reference, and every
#   dgp::reference symbol it defines is one defined by LOCAL_OPS_OBJECTS (the reference's
#   local operations), so no subdivision or query code of the reference is in it;
# - RUNNER (the student's) holds no dgp::reference symbol at all.
#   cmake -DNM=nm -DRUNNER=exe -DREFERENCE_OPS_RUNNER=exe -DLOCAL_OPS_OBJECTS=a.o|b.o
#         -P reference_ops_symbols.cmake

# The demangled dgp::reference names (without parameters) that `files` define.
function(reference_definitions out)
  execute_process(COMMAND ${NM} -C --defined-only ${ARGN} RESULT_VARIABLE code
                  OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "nm failed on ${ARGN}: ${err}")
  endif()
  string(REGEX MATCHALL "dgp::reference::[A-Za-z0-9_:]+" names "${text}")
  list(REMOVE_DUPLICATES names)
  set(${out} ${names} PARENT_SCOPE)
endfunction()

string(REPLACE "|" ";" objects "${LOCAL_OPS_OBJECTS}")
reference_definitions(allowed ${objects})
reference_definitions(held ${REFERENCE_OPS_RUNNER})
foreach(operation flip_edge split_edge collapse_edge triangulate_face collapse_face
                  dissolve_edge extrude_face)
  if(NOT "dgp::reference::${operation}" IN_LIST held)
    message(FATAL_ERROR "${REFERENCE_OPS_RUNNER} lacks the reference's ${operation}")
  endif()
endforeach()
set(strays "")
foreach(name IN LISTS held)
  if(NOT name IN_LIST allowed OR name MATCHES "subdivide|closest_point|bvh|ray_triangle")
    list(APPEND strays ${name})
  endif()
endforeach()
if(strays)
  message(FATAL_ERROR "${REFERENCE_OPS_RUNNER} holds reference code beyond its local "
                      "operations: ${strays}")
endif()
list(LENGTH held count)
execute_process(COMMAND ${NM} -C ${RUNNER} OUTPUT_VARIABLE text RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "nm failed on ${RUNNER}")
endif()
string(REGEX MATCHALL "dgp::reference::[A-Za-z0-9_:]+" student_held "${text}")
if(student_held)
  list(REMOVE_DUPLICATES student_held)
  message(FATAL_ERROR "${RUNNER} holds reference code: ${student_held}")
endif()
message(STATUS "${REFERENCE_OPS_RUNNER}: ${count} dgp::reference symbols, all of the local "
               "operations; ${RUNNER}: none")
