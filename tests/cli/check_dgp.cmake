# Runs `dgp` once and checks its exit code and output. Used by tests/cli/CMakeLists.txt:
#   cmake -DDGP=path -DARGS=a|b|c -DCODE=n [-DSTDOUT=regex] [-DSTDERR=regex]
#         [-DSTDERR_LINES=n] [-DNOT_STDOUT=regex] [-DLISTING=1] [-DSTDOUT_FILE=path]
#         -P check_dgp.cmake
# ARGS separates arguments with '|'. LISTING=1 checks that a `dgp validate` listing has one
# line per problem: as many "FILE: ..." lines before the summary as the summary counts.
cmake_minimum_required(VERSION 3.22)

string(REPLACE "|" ";" args "${ARGS}")
if(DEFINED STDOUT_FILE)  # e.g. /dev/full: stdout cannot be written
  execute_process(COMMAND "${DGP}" ${args} RESULT_VARIABLE code OUTPUT_FILE "${STDOUT_FILE}"
                  ERROR_VARIABLE err)
  set(out "")
else()
  execute_process(COMMAND "${DGP}" ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
endif()
set(shown "dgp ${args}\n--- exit: ${code}\n--- stdout:\n${out}--- stderr:\n${err}")

if(NOT code STREQUAL "${CODE}")
  message(FATAL_ERROR "expected exit ${CODE}, got ${code}\n${shown}")
endif()
if(err MATCHES "terminate|Abort|Sanitizer|runtime error|Segmentation")
  message(FATAL_ERROR "crash-like stderr\n${shown}")
endif()
if(DEFINED STDOUT AND NOT out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}'\n${shown}")
endif()
if(DEFINED NOT_STDOUT AND out MATCHES "${NOT_STDOUT}")
  message(FATAL_ERROR "stdout matches '${NOT_STDOUT}' but should not\n${shown}")
endif()
if(DEFINED STDERR AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}'\n${shown}")
endif()
if(DEFINED STDERR_LINES)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(NOT lines EQUAL STDERR_LINES OR (lines GREATER 0 AND NOT err MATCHES "\n$"))
    message(FATAL_ERROR "expected ${STDERR_LINES} stderr line(s), got ${lines}\n${shown}")
  endif()
endif()

if(LISTING)
  if(NOT out MATCHES "invalid[^\n]*\\(([0-9]+) (problem|violation)s?\\)\n$")
    message(FATAL_ERROR "no summary line 'FILE: invalid ... (N problems)' at the end\n${shown}")
  endif()
  set(counted ${CMAKE_MATCH_1})
  if(out MATCHES "[.][.][.] and [0-9]+ more")
    message(FATAL_ERROR "the listing was capped, not every problem is listed\n${shown}")
  endif()
  # Brackets and semicolons would change how CMake splits the list.
  string(REGEX REPLACE "[][;]" "_" body "${out}")
  string(REGEX REPLACE "\n$" "" body "${body}")
  string(REPLACE "\n" ";" lines "${body}")
  list(LENGTH lines n)
  math(EXPR listed "${n} - 1")
  if(NOT listed EQUAL counted OR listed LESS 1)
    message(FATAL_ERROR "${listed} listed line(s) but the summary counts ${counted}\n${shown}")
  endif()
  list(GET args 1 file)
  foreach(line IN LISTS lines)
    string(FIND "${line}" "${file}: " at)
    if(NOT at EQUAL 0)
      message(FATAL_ERROR "line does not start with the file name: '${line}'\n${shown}")
    endif()
  endforeach()
endif()
