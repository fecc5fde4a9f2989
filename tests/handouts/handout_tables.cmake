# Each handout's table of graded tests is the block `dgp grade --list --markdown` prints for
# its assignment, so the rubric cannot drift from the catalog. Driven by the catalog: every
# block the command prints must sit, unchanged, in handouts/ASSIGNMENT-*.md, and every
# handout holding such a block must get one from the command.
# Run as: cmake -DDGP=... -DSOURCE_DIR=... -DWORK=... -P handout_tables.cmake
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${DGP} grade --list --markdown
                OUTPUT_VARIABLE generated ERROR_VARIABLE errors RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "dgp grade --list --markdown exited ${code}:\n${errors}")
endif()

set(begin_marker "<!-- graded-tests ")
set(end_marker "<!-- end graded-tests -->")

# The block of `text` that starts at `begin` (a whole marker line), markers included.
function(block_from text begin out)
  string(FIND "${text}" "${begin}" start)
  if(start EQUAL -1)
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${text}" ${start} -1 rest)
  string(FIND "${rest}" "${end_marker}" stop)
  if(stop EQUAL -1)
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  string(LENGTH "${end_marker}" end_length)
  math(EXPR stop "${stop} + ${end_length}")
  string(SUBSTRING "${rest}" 0 ${stop} block)
  set(${out} "${block}" PARENT_SCOPE)
endfunction()

set(failures "")
set(checked_handouts "")
set(rest "${generated}")
while(TRUE)
  string(FIND "${rest}" "${begin_marker}" start)
  if(start EQUAL -1)
    break()
  endif()
  string(SUBSTRING "${rest}" ${start} -1 rest)
  string(FIND "${rest}" "\n" line_end)
  string(SUBSTRING "${rest}" 0 ${line_end} begin_line)
  string(REGEX REPLACE "^<!-- graded-tests ([^:]+):.*" "\\1" assignment "${begin_line}")
  block_from("${rest}" "${begin_line}" expected)
  string(LENGTH "${expected}" length)
  string(SUBSTRING "${rest}" ${length} -1 rest)

  file(GLOB handout RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/handouts/${assignment}-*.md)
  list(LENGTH handout count)
  if(NOT count EQUAL 1)
    string(APPEND failures "assignment ${assignment} has graded tests but ${count} handouts "
           "handouts/${assignment}-*.md (expected one)\n")
    continue()
  endif()
  list(APPEND checked_handouts ${handout})
  file(READ ${SOURCE_DIR}/${handout} text)
  block_from("${text}" "${begin_line}" found)
  if(found STREQUAL expected)
    message(STATUS "${handout}: the table of ${assignment} is the catalog's")
    continue()
  endif()
  file(WRITE ${WORK}/${assignment}.expected.md "${expected}\n")
  file(WRITE ${WORK}/${assignment}.handout.md "${found}\n")
  execute_process(COMMAND diff -u ${WORK}/${assignment}.handout.md ${WORK}/${assignment}.expected.md
                  OUTPUT_VARIABLE difference)
  if(found STREQUAL "")
    set(difference "(no block starting with the line `${begin_line}`)")
  endif()
  string(APPEND failures "${handout}: its table of graded tests differs from the catalog's; "
         "replace the block with the output of `dgp grade --list --markdown`:\n${difference}\n")
endwhile()

if(checked_handouts STREQUAL "")
  string(APPEND failures "dgp grade --list --markdown printed no table\n")
endif()
# A handout whose assignment left the catalog keeps no stale table.
file(GLOB handouts RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/handouts/*.md)
foreach(handout IN LISTS handouts)
  file(READ ${SOURCE_DIR}/${handout} text)
  string(FIND "${text}" "${begin_marker}" start)
  if(NOT start EQUAL -1 AND NOT handout IN_LIST checked_handouts)
    string(APPEND failures "${handout} holds a table of graded tests that the catalog does not "
           "generate\n")
  endif()
endforeach()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${failures}")
endif()
