# `dgp compare --json`: a mesh is at distance 0 from itself, and a grid moved by 0.25 along
# its normal is at 0.25 / sqrt(2) of its bounding-box diagonal (sqrt(2)) in every figure.
#   cmake -DDGP=path -DWORK=dir -P compare_json.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/../cli/dgp_run.cmake)
file(MAKE_DIRECTORY "${WORK}")

function(json_get json key out_var)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${key})
  if(error)
    message(FATAL_ERROR "no key '${key}' (${error}):\n${json}")
  endif()
  set(${out_var} "${value}" PARENT_SCOPE)
endfunction()

# Itself: every distance below 1e-12 (rounding only), the sample count as asked.
dgp_run(0 json compare --json --samples 2000 scenes/nefertiti.off scenes/nefertiti.off)
foreach(key hausdorff hausdorff_a_to_b hausdorff_b_to_a mean rms)
  json_get("${json}" ${key} value)
  if(NOT value LESS 1e-12)
    message(FATAL_ERROR "nefertiti vs itself: ${key} is ${value}, expected 0\n${json}")
  endif()
endforeach()
json_get("${json}" samples samples)
json_get("${json}" diagonal diagonal)
if(NOT samples EQUAL 2000 OR NOT diagonal GREATER 0)
  message(FATAL_ERROR "samples ${samples} (expected 2000), diagonal ${diagonal}\n${json}")
endif()

# A grid and the same grid moved up by 0.25.
dgp_run(0 ignored primitive grid --param nx=4 --param ny=4 -o "${WORK}/grid.obj")
file(READ "${WORK}/grid.obj" obj)
string(REGEX REPLACE "(\nv [^ \n]+ [^ \n]+) [^\n]+" "\\1 0.25" moved "${obj}")
file(WRITE "${WORK}/grid_up.obj" "${moved}")
dgp_run(0 json compare --json --samples 500 --seed 7 "${WORK}/grid.obj" "${WORK}/grid_up.obj")
foreach(key hausdorff hausdorff_a_to_b hausdorff_b_to_a mean rms)
  json_get("${json}" ${key} value)
  if(NOT value MATCHES "^0\\.17677669529[0-9]*$")
    message(FATAL_ERROR "grid moved by 0.25: ${key} is ${value}, expected 0.1767766953\n${json}")
  endif()
endforeach()

# A file of points only: no surface to measure, exit 2 with one line naming it.
file(WRITE "${WORK}/points.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\n")
execute_process(COMMAND "${DGP}" compare scenes/cow.off "${WORK}/points.obj" RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "^dgp: error: [^\n]*points[.]obj[^\n]*\n$")
  message(FATAL_ERROR "points only: exit ${code}, stderr '${err}'")
endif()

# Whether they intersect: a mesh meets itself; the grid and the moved grid do not meet.
dgp_run(0 json compare --json --samples 100 scenes/nefertiti.off scenes/nefertiti.off)
json_get("${json}" intersect meets)
if(NOT meets)
  message(FATAL_ERROR "nefertiti vs itself: expected intersect true\n${json}")
endif()
dgp_run(0 json compare --json --samples 100 "${WORK}/grid.obj" "${WORK}/grid_up.obj")
json_get("${json}" intersect meets)
json_get("${json}" intersecting_pairs pairs)
if(meets OR NOT pairs EQUAL 0)
  message(FATAL_ERROR "grid vs moved grid: expected intersect false, 0 pairs\n${json}")
endif()
