# Hostile submissions whose text tries to forge the grader's reports: a student folder
# named with terminal escapes (clear the screen, set the title) and a newline followed by
# a fake gradebook row, a folder named like a spreadsheet formula, and a flip_edge that
# throws a message holding escapes and fake grader lines. The terminal output of
# `dgp grade-all` and `dgp grade` must hold no control byte, no line may start with the
# fake text, and the gradebook cell must be text.
#   cmake -DDGP=dgp -DSOURCE=repo -DWORK=dir -P forged_report.cmake
file(REMOVE_RECURSE ${WORK})
string(ASCII 27 esc)
string(ASCII 7 bel)
set(subs ${WORK}/submissions)
set(mallory "mallory${esc}[2J${esc}]0;owned${bel}\nFAKE 165")
set(formula "=1+1")
foreach(student "${mallory}" "${formula}")
  file(MAKE_DIRECTORY "${subs}/${student}/student")
endforeach()
file(READ ${SOURCE}/student/local_ops.cpp stubs)
set(stub_throw "throw NotImplemented(\"flip_edge\", \"A1 §2\");")
string(FIND "${stubs}" "${stub_throw}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the flip_edge stub changed: update this test")
endif()
string(REPLACE "${stub_throw}"
       "throw std::runtime_error(\"oops\\nA1.flip.interior  10/10  passed\\n\\x1b[2JTotal  165/165\");"
       hostile "${stubs}")
file(WRITE "${subs}/${mallory}/student/local_ops.cpp" "#include <stdexcept>\n${hostile}")
file(WRITE "${subs}/${formula}/student/local_ops.cpp" "${stubs}")

function(run)
  execute_process(COMMAND ${DGP} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "dgp ${ARGN}: exit ${code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# No ESC, BEL or CR, and no line that starts with student text.
function(check_terminal_text what text)
  foreach(byte "${esc}" "${bel}" "\r")
    string(FIND "${text}" "${byte}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${what}: a control byte reached the terminal:\n${text}")
    endif()
  endforeach()
  if(text MATCHES "(^|\n)(FAKE|A1[.]flip[.]interior  10/10|Total  165)")
    message(FATAL_ERROR "${what}: a line starts with the student's text:\n${text}")
  endif()
endfunction()

run(grade-all ${subs} -j 1 --only "A1.flip.interior" --csv ${WORK}/gradebook.csv)
message(STATUS "grade-all stdout:\n${out}\nstderr:\n${err}")
check_terminal_text("grade-all stdout" "${out}")
check_terminal_text("grade-all stderr" "${err}")
if(NOT out MATCHES "mallory[?]\\[2J[?]\\]0;owned[?][?]FAKE 165  0/")
  message(FATAL_ERROR "the hostile name is not shown filtered on one row:\n${out}")
endif()

file(READ ${WORK}/gradebook.csv csv)
if(NOT csv MATCHES "\n'=1[+]1,0,")
  message(FATAL_ERROR "the formula-like name is not neutralised in the gradebook:\n${csv}")
endif()

# The same submission under a name without ';' (a CMake list separator) for `dgp grade`.
set(alone "${WORK}/alone/mallory${esc}[2J${bel}\nFAKE 165")
file(COPY "${subs}/${mallory}/student" DESTINATION "${alone}")
# Called directly: an unbalanced '[' in a list element stops CMake splitting ${ARGN}.
execute_process(COMMAND ${DGP} grade --submission "${alone}" --only "A1.flip.interior"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "dgp grade --submission: exit ${code}\nstdout:\n${out}\nstderr:\n${err}")
endif()
message(STATUS "grade stdout:\n${out}")
check_terminal_text("grade stdout" "${out}")
if(NOT out MATCHES "Grading mallory[?]\\[2J[?][?]FAKE 165 [(]track student[)]\n")
  message(FATAL_ERROR "the 'Grading' header does not show the filtered name:\n${out}")
endif()
if(NOT out MATCHES "\n    [|] A1[.]flip[.]interior  10/10  passed\n    [|] [?]\\[2JTotal  165/165\n")
  message(FATAL_ERROR "the student's message lines are not marked as the student's:\n${out}")
endif()
