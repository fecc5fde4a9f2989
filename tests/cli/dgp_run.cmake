# Shared by the scenario scripts: dgp_run(CODE out_var arg...) runs "${DGP} arg..." and
# fails the test unless it exits with CODE; out_var receives stdout.
# dgp_counts(file prefix) sets prefix_vertices/_edges/_faces/_genus/_boundary_loops from
# `dgp info --json file`.

function(dgp_run expected out_var)
  execute_process(COMMAND "${DGP}" ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code STREQUAL "${expected}")
    message(FATAL_ERROR "dgp ${ARGN}: expected exit ${expected}, got ${code}\n"
                        "--- stdout:\n${out}--- stderr:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(dgp_counts file prefix)
  dgp_run(0 json info --json "${file}")
  foreach(key vertices edges faces genus boundary_loops components)
    string(JSON value ERROR_VARIABLE error GET "${json}" ${key})
    if(error)
      message(FATAL_ERROR "dgp info --json ${file}: no key '${key}' (${error})\n${json}")
    endif()
    set(${prefix}_${key} "${value}" PARENT_SCOPE)
  endforeach()
endfunction()

# Fails unless the two count sets are equal.
function(dgp_expect_same_counts a b what)
  foreach(key vertices edges faces genus boundary_loops components)
    if(NOT "${${a}_${key}}" STREQUAL "${${b}_${key}}")
      message(FATAL_ERROR "${what}: ${key} ${${a}_${key}} became ${${b}_${key}}")
    endif()
  endforeach()
endfunction()
