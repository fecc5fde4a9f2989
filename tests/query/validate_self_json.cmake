# `dgp validate --self-intersections --json`: the count and the pairs of a mesh with one
# crossing pair, and zero pairs (exit 0) for a closed mesh without any.
#   cmake -DDGP=path -P validate_self_json.cmake
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/../cli/dgp_run.cmake)

dgp_run(1 json validate --self-intersections --json tests/query/data/fan_crossing.obj)
string(JSON count GET "${json}" self_intersecting_pairs)
string(JSON listed LENGTH "${json}" pairs)
string(JSON a GET "${json}" pairs 0 faces 0)
string(JSON b GET "${json}" pairs 0 faces 1)
string(JSON z GET "${json}" pairs 0 point 2)
if(NOT count EQUAL 1 OR NOT listed EQUAL 1 OR NOT a EQUAL 0 OR NOT b EQUAL 2 OR
   NOT z LESS 1e-12 OR NOT z GREATER -1e-12)
  message(FATAL_ERROR "fan_crossing: expected one pair, faces 0 and 2 at z = 0\n${json}")
endif()

dgp_run(0 json validate --self-intersections --json scenes/nefertiti.off)
string(JSON count GET "${json}" self_intersecting_pairs)
string(JSON valid GET "${json}" valid)
string(JSON listed LENGTH "${json}" pairs)
if(NOT count EQUAL 0 OR NOT valid OR NOT listed EQUAL 0)
  message(FATAL_ERROR "nefertiti: expected a valid mesh without pairs\n${json}")
endif()

dgp_run(1 json validate --self-intersections --json tests/data/bad/nonmanifold.obj)
string(JSON valid GET "${json}" valid)
if(valid)
  message(FATAL_ERROR "nonmanifold.obj: expected valid false\n${json}")
endif()
