# The GitHub Classroom workflow of the student release, run locally: the command of its
# grading step (id `dgp`) runs in a release-like tree whose `./lab` is this build's dgp,
# and what it hands the reporter step is GitHub Classroom's autograding result.
# Run as: cmake -DDGP=... -DSOURCE_DIR=... -DWORK=... -DHAVE_REFERENCE=ON|OFF -P classroom_workflow.cmake
cmake_minimum_required(VERSION 3.20)
set(only "A1.flip.*")  # a few tests keep the run short; the format is the same for all

# The workflow: at the top in the student release, in its template in the instructor's tree.
set(template ${SOURCE_DIR})
if(NOT EXISTS ${template}/.github/workflows/classroom.yml)
  set(template ${SOURCE_DIR}/src/release/student_tree)
endif()
set(workflow ${template}/.github/workflows/classroom.yml)
if(NOT EXISTS ${workflow})
  message(FATAL_ERROR "no GitHub Classroom workflow: neither .github/workflows/classroom.yml "
                      "nor src/release/student_tree/.github/workflows/classroom.yml")
endif()
file(READ ${workflow} yaml)

# The reporter reads the step's output from DGP_RESULTS (runner id `dgp`, upper-cased).
foreach(needed "\n  - push\n" "uses: classroom-resources/autograding-grading-reporter@v1"
        "DGP_RESULTS: \"\${{ steps.dgp.outputs.result }}\"" "runners: dgp" "checks: write")
  string(FIND "${yaml}" "${needed}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${workflow} lacks `${needed}`")
  endif()
endforeach()

# The grading step's command: the `run:` line after `id: dgp`.
file(STRINGS ${workflow} lines)
set(command "")
set(in_step FALSE)
foreach(line IN LISTS lines)
  if(line MATCHES "^ +id: dgp$")
    set(in_step TRUE)
  elseif(in_step AND line MATCHES "^ +run: (.+)$")
    set(command "${CMAKE_MATCH_1}")
    break()
  elseif(in_step AND line MATCHES "^ +- ")
    break()
  endif()
endforeach()
if(command STREQUAL "")
  message(FATAL_ERROR "${workflow}: the step with id `dgp` has no one-line `run:` command")
endif()
message(STATUS "the grading step runs: ${command}")

# Runs the command in a fresh release-like tree whose ./lab runs `lab_body`; returns the
# decoded result in `out_json` and the command's output in `out_log`.
function(run_step name lab_body out_json out_log)
  set(tree ${WORK}/${name})
  file(REMOVE_RECURSE ${tree})
  file(MAKE_DIRECTORY ${tree})
  file(COPY ${template}/.github DESTINATION ${tree})
  file(WRITE ${tree}/lab "#!/bin/sh\n${lab_body}\n")
  file(CHMOD ${tree}/lab PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  file(WRITE ${tree}/github_output "")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env GITHUB_OUTPUT=${tree}/github_output
                          bash -e -c "${command}"
                  WORKING_DIRECTORY ${tree} RESULT_VARIABLE code
                  OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${name}: the grading step exited ${code} (it must always hand a "
                        "result to the reporter):\n${log}")
  endif()
  file(STRINGS ${tree}/github_output outputs)
  list(FILTER outputs INCLUDE REGEX "^result=")
  list(LENGTH outputs count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "${name}: the step set `result` ${count} times in GITHUB_OUTPUT:\n${log}")
  endif()
  string(REGEX REPLACE "^result=" "" encoded "${outputs}")
  file(WRITE ${tree}/result.b64 "${encoded}")
  execute_process(COMMAND base64 -d ${tree}/result.b64 OUTPUT_VARIABLE json RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${name}: `result` is not base64: ${encoded}")
  endif()
  set(${out_json} "${json}" PARENT_SCOPE)
  set(${out_log} "${log}" PARENT_SCOPE)
endfunction()

# Checks a result: version 1, its status, max_score and the sum of the tests' scores.
function(check_result name json status max score)
  string(JSON version ERROR_VARIABLE error GET "${json}" version)
  if(error)
    message(FATAL_ERROR "${name}: the result is not GitHub Classroom's JSON (${error}):\n${json}")
  endif()
  string(JSON got_status GET "${json}" status)
  string(JSON got_max GET "${json}" max_score)
  string(JSON tests LENGTH "${json}" tests)
  set(sum 0)
  math(EXPR last "${tests} - 1")
  foreach(k RANGE ${last})
    string(JSON test_name GET "${json}" tests ${k} name)
    string(JSON test_status GET "${json}" tests ${k} status)
    string(JSON test_score GET "${json}" tests ${k} score)
    if(NOT test_status MATCHES "^(pass|fail|error)$" OR test_name STREQUAL "")
      message(FATAL_ERROR "${name}: test ${k} has name '${test_name}', status '${test_status}'")
    endif()
    math(EXPR sum "${sum} + ${test_score}")
  endforeach()
  if(score STREQUAL "ANY")  # the student's own code: whatever it scores, consistently
    set(score ${sum})
    if(sum EQUAL max)
      set(status pass)
    else()
      set(status fail)
    endif()
  endif()
  if(NOT version EQUAL 1 OR NOT got_status STREQUAL status OR NOT got_max EQUAL max
     OR NOT sum EQUAL score)
    message(FATAL_ERROR "${name}: expected version 1, status ${status}, ${score}/${max}; got "
                        "version ${version}, status ${got_status}, ${sum}/${got_max}:\n${json}")
  endif()
  message(STATUS "${name}: ${got_status}, ${sum}/${got_max} points in ${tests} tests")
  set(result_score ${sum} PARENT_SCOPE)
endfunction()

# The selection's visible points, from the catalog.
execute_process(COMMAND ${DGP} grade --list --markdown --only ${only} OUTPUT_VARIABLE listing)
if(NOT listing MATCHES "\n- A1: ([0-9]+) points in ([0-9]+) visible tests")
  message(FATAL_ERROR "dgp grade --list --markdown --only ${only} printed no A1 total:\n${listing}")
endif()
set(max ${CMAKE_MATCH_1})

# A release-like tree grades the visible tests against tests/expected (--expected-files).
set(grade "[ \"$1\" = grade ] || exit 2\nshift\nexec ${DGP} grade --expected-files --only '${only}'")
# The instructor's tree holds the stubs (0 points); a student release holds the student's
# own code, which may score anything.
if(HAVE_REFERENCE)
  set(stub_score 0)
  set(stub_status fail)
else()
  set(stub_score ANY)
  set(stub_status ANY)
endif()
run_step(student "${grade} \"$@\"" json log)
check_result(student "${json}" ${stub_status} ${max} ${stub_score})
if(NOT log MATCHES "\nPoints ${result_score}/${max}\n")
  message(FATAL_ERROR "student: the log has no `Points ${result_score}/${max}` line:\n${log}")
endif()

if(HAVE_REFERENCE)
  run_step(reference "${grade} --track reference \"$@\"" json log)
  check_result(reference "${json}" pass ${max} ${max})
  if(NOT log MATCHES "\nPoints ${max}/${max}\n")
    message(FATAL_ERROR "reference: the log has no `Points ${max}/${max}` line:\n${log}")
  endif()
endif()

# A build that fails before grading still hands the reporter a result: an error at 0.
run_step(broken_build "echo 'student/local_ops.cpp:3: error: expected' >&2\nexit 1" json log)
check_result(broken_build "${json}" error 0 0)
string(JSON message GET "${json}" tests 0 message)
if(NOT message MATCHES "exited with status 1")
  message(FATAL_ERROR "broken_build: the message does not say why: ${message}")
endif()
