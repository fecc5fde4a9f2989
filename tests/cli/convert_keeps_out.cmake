# A failing dgp convert never damages an existing OUT and leaves no temporary file behind:
# a parse error (exit 2), a non-manifold input (exit 1), a missing input (exit 2).
#   cmake -DDGP=path -DBAD=dir-of-bad-files -DWORK=dir -P convert_keeps_out.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/dgp_run.cmake)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(sentinel "precious data that a failed conversion must not destroy\n")

foreach(case "2;truncated.ply;out.off" "2;garbage.off;out.obj" "1;nonmanifold.obj;out.ply"
        "2;does-not-exist.obj;out.off" "2;nan.obj;out.off")
  list(GET case 0 code)
  list(GET case 1 input)
  list(GET case 2 output)
  file(WRITE "${WORK}/${output}" "${sentinel}")
  dgp_run(${code} out convert "${BAD}/${input}" "${WORK}/${output}")
  file(READ "${WORK}/${output}" now)
  if(NOT now STREQUAL sentinel)
    message(FATAL_ERROR "convert ${input} ${output} changed the existing output")
  endif()
  file(GLOB leftovers "${WORK}/*dgp-tmp*")
  if(leftovers)
    message(FATAL_ERROR "convert ${input} left temporary files: ${leftovers}")
  endif()
endforeach()

# An unwritable destination (no such directory) is exit 2 and names OUT.
execute_process(COMMAND "${DGP}" convert "${BAD}/../../../scenes/nefertiti.off"
                "${WORK}/no/such/dir/out.off" RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "no/such/dir/out.off" OR err MATCHES "dgp-tmp")
  message(FATAL_ERROR "unwritable OUT: exit ${code}, stderr: ${err}")
endif()
