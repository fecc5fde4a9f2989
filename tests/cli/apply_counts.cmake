# dgp apply on a generated icosphere through the reference track: each operation exits 0,
# its OUT validates and the counts change as the contract says; a refusal exits 1 and
# writes the unchanged mesh.
#   cmake -DDGP=path -DWORK=dir -P apply_counts.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/dgp_run.cmake)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
dgp_run(0 out primitive icosphere --param levels=1 -o "${WORK}/ico.off")
dgp_counts("${WORK}/ico.off" before)

# op;selector;expected stdout;dV;dE;dF
foreach(case "flip;--edge|7;^flip e7: returned e7;0;0;0"
             "split;--edge|7;^split e7: returned v42;1;3;2"
             "collapse;--edge|7;^collapse e7: returned v[0-9]+;-1;-3;-2"
             "extrude;--face|3;^extrude f3: returned f3;3;6;3")
  list(GET case 0 op)
  list(GET case 1 selector)
  list(GET case 2 expected)
  string(REPLACE "|" ";" selector "${selector}")
  dgp_run(0 out apply ${op} "${WORK}/ico.off" ${selector} --track reference --checked
          -o "${WORK}/${op}.off")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "apply ${op}: stdout '${out}' does not match '${expected}'")
  endif()
  dgp_run(0 out validate "${WORK}/${op}.off")
  dgp_counts("${WORK}/${op}.off" after)
  set(index 3)
  foreach(key vertices edges faces)
    list(GET case ${index} delta)
    math(EXPR want "${before_${key}} + ${delta}")
    if(NOT after_${key} EQUAL want)
      message(FATAL_ERROR "apply ${op}: ${key} ${before_${key}} became ${after_${key}}, expected ${want}")
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
endforeach()

# A refusal (a boundary edge of a grid cannot flip) still writes OUT, unchanged.
dgp_run(0 out primitive grid -o "${WORK}/grid.off")
dgp_counts("${WORK}/grid.off" grid)
dgp_run(1 out apply flip "${WORK}/grid.off" --between 0 1 --track reference -o "${WORK}/refused.off")
dgp_counts("${WORK}/refused.off" refused)
dgp_expect_same_counts(grid refused "refused flip")
