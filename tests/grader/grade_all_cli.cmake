# dgp grade-all on a small folder of submissions: two copies of the stubs (a folder and a
# zip), one that does not compile, and a stray file. Checks the exit code, the gradebook
# and the per-student results.json; then that bad usage exits 2.
#   cmake -DDGP=dgp -DSOURCE=repo -DWORK=dir -P grade_all_cli.cmake
file(REMOVE_RECURSE ${WORK})
set(subs ${WORK}/submissions)
file(MAKE_DIRECTORY ${subs}/alice/student ${subs}/carol/student ${WORK}/zip/student)
file(COPY ${SOURCE}/student/local_ops.cpp DESTINATION ${subs}/alice/student)
file(COPY ${SOURCE}/student/local_ops.cpp DESTINATION ${WORK}/zip/student)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${subs}/bob.zip --format=zip student
                WORKING_DIRECTORY ${WORK}/zip RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cannot make bob.zip")
endif()
file(WRITE ${subs}/carol/student/local_ops.cpp "this is not C++ {\n")
file(WRITE ${subs}/README.txt "not a submission\n")

function(run expected_code)
  execute_process(COMMAND ${DGP} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "dgp ${ARGN}: exit ${code}, expected ${expected_code}\n"
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run(0 grade-all ${subs} -j 2 --only "A1.flip.*" --csv ${WORK}/gradebook.csv --out ${WORK}/out)
message(STATUS "stdout:\n${out}\nstderr:\n${err}")
# Not a terminal: one progress line per finished submission.
string(REGEX MATCHALL "grade-all: \\[[0-9]/3\\]" progress "${err}")
list(LENGTH progress lines)
if(NOT lines EQUAL 3)
  message(FATAL_ERROR "expected 3 progress lines on stderr, got ${lines}:\n${err}")
endif()

file(STRINGS ${WORK}/gradebook.csv rows)
list(LENGTH rows count)
if(NOT count EQUAL 4)
  message(FATAL_ERROR "expected a header and 3 rows, got ${count}:\n${rows}")
endif()
list(GET rows 0 header)
list(GET rows 1 alice)
list(GET rows 2 bob)
list(GET rows 3 carol)
foreach(check IN ITEMS "header|^student,total,max,A1,status\r?$" "alice|^alice,0,[0-9.]+,0,graded\r?$"
               "bob|^bob,0,[0-9.]+,0,graded\r?$" "carol|^carol,0,[0-9.]+,0,did not compile\r?$")
  string(REPLACE "|" ";" pair "${check}")
  list(GET pair 0 name)
  list(GET pair 1 pattern)
  if(NOT "${${name}}" MATCHES "${pattern}")
    message(FATAL_ERROR "gradebook row ${name} is '${${name}}', expected ${pattern}")
  endif()
endforeach()
foreach(student alice bob carol)
  file(READ ${WORK}/out/${student}/results.json json)
  string(JSON score GET "${json}" score)
  if(NOT score EQUAL 0)
    message(FATAL_ERROR "${student}: results.json score ${score}, expected 0 (stubs)")
  endif()
endforeach()

# Bad usage: exit 2 with one line naming the problem, and no grading.
run(2 grade-all ${WORK}/no-such-folder --csv ${WORK}/never.csv)
if(NOT err MATCHES "no-such-folder" OR EXISTS ${WORK}/never.csv)
  message(FATAL_ERROR "a missing DIR must be named, and no gradebook written:\n${err}")
endif()
run(2 grade-all ${subs} -j 0)
run(2 grade-all ${subs} --csv ${WORK}/no-such-folder/gradebook.csv)
