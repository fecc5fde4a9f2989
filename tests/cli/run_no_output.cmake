# A failing dgp run or dgp subdivide writes no OUT and leaves no temporary file behind:
# each case "code;arguments separated by |" runs with OUT absent and must exit with code.
#   cmake -DDGP=path -DWORK=dir -DCASES=... -P run_no_output.cmake
# In CASES, @OUT@ stands for the output path and @WORK@ for the work directory.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/dgp_run.cmake)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
dgp_run(0 out primitive icosphere -o "${WORK}/ico.off")
dgp_run(0 out primitive cube -o "${WORK}/cube.off")
set(out_file "${WORK}/out.off")

string(REPLACE "^" ";" cases "${CASES}")
foreach(case IN LISTS cases)
  string(REPLACE "@OUT@" "${out_file}" case "${case}")
  string(REPLACE "@WORK@" "${WORK}" case "${case}")
  string(REPLACE "|" ";" case "${case}")
  list(POP_FRONT case code)
  file(REMOVE "${out_file}")
  dgp_run(${code} out ${case})
  if(EXISTS "${out_file}")
    message(FATAL_ERROR "dgp ${case}: exit ${code} but wrote ${out_file}")
  endif()
  file(GLOB leftovers "${WORK}/*dgp-tmp*")
  if(leftovers)
    message(FATAL_ERROR "dgp ${case} left temporary files: ${leftovers}")
  endif()
endforeach()
