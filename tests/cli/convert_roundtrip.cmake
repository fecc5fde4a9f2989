# dgp convert SRC -> OBJ -> binary PLY -> OFF, and PLY -> ASCII PLY -> OBJ: every step
# exits 0, every file validates, and counts, genus and boundary loops never change.
#   cmake -DDGP=path -DSRC=mesh -DWORK=dir -P convert_roundtrip.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/dgp_run.cmake)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
dgp_counts("${SRC}" src)

set(previous "${SRC}")
foreach(step a.obj b.ply c.off)
  dgp_run(0 out convert "${previous}" "${WORK}/${step}")
  dgp_run(0 out validate "${WORK}/${step}")
  dgp_counts("${WORK}/${step}" got)
  dgp_expect_same_counts(src got "${previous} -> ${step}")
  set(previous "${WORK}/${step}")
endforeach()

dgp_run(0 out convert "${WORK}/b.ply" "${WORK}/d.ply" --ascii)
file(READ "${WORK}/d.ply" head LIMIT 40)
if(NOT head MATCHES "format ascii")
  message(FATAL_ERROR "--ascii did not write an ASCII PLY: ${head}")
endif()
file(READ "${WORK}/b.ply" head LIMIT 60)
if(NOT head MATCHES "format binary_little_endian")
  message(FATAL_ERROR "a .ply is binary by default: ${head}")
endif()
dgp_run(0 out convert "${WORK}/d.ply" "${WORK}/e.obj")
dgp_counts("${WORK}/e.obj" got)
dgp_expect_same_counts(src got "b.ply -> d.ply (ascii) -> e.obj")

# Converting a file onto itself works too (through the temporary file).
dgp_run(0 out convert "${WORK}/c.off" "${WORK}/c.off")
dgp_counts("${WORK}/c.off" got)
dgp_expect_same_counts(src got "c.off -> c.off")
