# Prerequisite independence (handout A2 §7) on a broken split: the variant's runner must
# lose points on A1.split.*, keep full points on every A2 Loop test that carries points
# (they run on the reference's local operations, RUNNER-reference-ops), and fail the
# informational Loop on its own split and flip, which shows the bug does reach Loop there.
#   cmake -DDGP=dgp -DRUNNER=runner -DID=id -DWORK=dir -P prerequisite_variant.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# Grades `only` into WORK/<name>.json and leaves its JSON in `out`.
function(grade_into out name only)
  execute_process(COMMAND ${DGP} grade --runner ${RUNNER} --track student --only ${only}
                          --results-json ${WORK}/${name}.json
                  RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT EXISTS ${WORK}/${name}.json OR code GREATER 1)
    message(FATAL_ERROR "variant ${ID}: dgp grade --only ${only} exited with ${code}\n"
                        "stdout:\n${stdout}\nstderr:\n${stderr}")
  endif()
  file(READ ${WORK}/${name}.json json)
  set(${out} "${json}" PARENT_SCOPE)
endfunction()

grade_into(a1 a1 "A1.split.*")
string(JSON a1_score GET "${a1}" score)
string(JSON a1_max GET "${a1}" extra_data max_score)
if(NOT a1_score LESS a1_max)
  message(FATAL_ERROR "variant ${ID}: A1.split.* scored ${a1_score}/${a1_max}: the broken split "
                      "must lose A1's points")
endif()

grade_into(a2 a2 "A2.loop.*")
string(JSON count LENGTH "${a2}" tests)
math(EXPR last "${count} - 1")
set(graded 0)
set(informational "")
set(lost "")
foreach(i RANGE ${last})
  string(JSON id GET "${a2}" tests ${i} number)
  string(JSON status GET "${a2}" tests ${i} status)
  string(JSON max GET "${a2}" tests ${i} max_score)
  if(max EQUAL 0)
    list(APPEND informational "${id} ${status}")
  elseif(status STREQUAL "passed")
    math(EXPR graded "${graded} + 1")
  else()
    string(JSON output GET "${a2}" tests ${i} output)
    list(APPEND lost "${id}: ${output}")
  endif()
endforeach()
if(lost)
  string(REPLACE ";" "\n  " lost "${lost}")
  message(FATAL_ERROR "variant ${ID}: its broken split cost A2 points on the reference's local "
                      "operations:\n  ${lost}")
endif()
if(graded EQUAL 0 OR NOT informational MATCHES "failed")
  message(FATAL_ERROR "variant ${ID}: expected graded Loop tests at full marks (${graded}) and "
                      "the informational one on its own split failed (${informational})")
endif()
message(STATUS "variant ${ID}: A1.split.* ${a1_score}/${a1_max}; ${graded} graded Loop tests "
               "at full marks on the reference's split and flip; on its own: ${informational}")
