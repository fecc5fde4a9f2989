# Every primitive of `dgp primitive --list`, written with its defaults (as OFF, binary PLY
# and jittered OBJ), passes `dgp validate`.
#   cmake -DDGP=path -DWORK=dir -P primitives_valid.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/dgp_run.cmake)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
dgp_run(0 listing primitive --list)
# Names start a line; parameter lines are indented.
string(REGEX MATCHALL "(^|\n)[a-z][a-z0-9_]*" names "${listing}")
list(TRANSFORM names STRIP)
list(LENGTH names count)
if(count LESS 5)
  message(FATAL_ERROR "expected at least 5 primitives, --list printed:\n${listing}")
endif()

foreach(name IN LISTS names)
  foreach(file ${name}.off ${name}.ply)
    dgp_run(0 out primitive ${name} -o "${WORK}/${file}")
    dgp_run(0 out validate "${WORK}/${file}")
    if(NOT out MATCHES "valid \\([0-9]+ vertices")
      message(FATAL_ERROR "validate ${file}: ${out}")
    endif()
  endforeach()
  dgp_run(0 out primitive ${name} --jitter 0.3 --seed 7 -o "${WORK}/${name}-jitter.obj")
  dgp_run(0 out validate "${WORK}/${name}-jitter.obj")
  dgp_counts("${WORK}/${name}.off" plain)
  dgp_counts("${WORK}/${name}-jitter.obj" jittered)
  dgp_expect_same_counts(plain jittered "${name}: jitter")
endforeach()
message(STATUS "validated ${count} primitives: ${names}")
