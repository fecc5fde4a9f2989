# The Gradescope bundle in a simulated Gradescope layout: PREFIX/autograder/{source,
# submission,results} stand for /autograder/... (the scripts take the root from
# DGP_AUTOGRADER_ROOT). Writes the bundle, checks what it holds, unpacks it into source/,
# runs setup.sh, then run_autograder (copied to PREFIX/autograder/ as Gradescope does) on
# four submissions, the reference, the stubs, one that does not compile and a hostile one
# (two: one attacks the sandbox, one reads the reference's sources), and on a judge that
# crashes and one that hangs. Each must leave exactly one valid
# results.json with the expected score.
#   cmake -DDGP=dgp -DSOURCE=repo -DBUILD=build -DWORK=dir [-DFULL=ON] -P autograder_gradescope.cmake
# BUILD: setup.sh's build step runs on this already-built tree (ninja finds it up to date),
# so the judge used is this tree's. FULL=ON: setup.sh configures and builds the unpacked
# bundle itself in release mode (minutes), and that judge grades.
cmake_minimum_required(VERSION 3.22)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(prefix ${WORK}/gradescope/autograder)
set(bundle ${WORK}/bundle.zip)
if(FULL)
  set(judge_build ${prefix}/source/build/release)
else()
  set(judge_build ${BUILD})
endif()

function(run expected_code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "${ARGN}: exit ${code}, expected ${expected_code}\n"
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# require(MESSAGE CONDITION...): stops with MESSAGE unless CONDITION (if() syntax) holds.
function(require message)
  if(${ARGN})
  else()
    message(FATAL_ERROR "${message}")
  endif()
endfunction()

# --- the bundle: written, refused over an existing file without --force, and its contents
run(0 ${DGP} release autograder --out ${bundle})
run(2 ${DGP} release autograder --out ${bundle})
require("an existing bundle must be refused naming --force:\n${err}" err MATCHES "--force")
run(2 ${DGP} release autograder --out ${WORK}/bundle.tar)
run(0 ${DGP} release autograder --out ${bundle} --force)
run(0 unzip -Z1 ${bundle})
string(REGEX REPLACE "\n$" "" entries "${out}")
string(REPLACE "\n" ";" entries "${entries}")
foreach(entry setup.sh run_autograder finish_results.cmake autograder.conf manifest.txt
        README.md lab CMakeLists.txt src/grader/grade.cpp student/local_ops.cpp scenes/cow.off)
  require("the bundle lacks ${entry}" entry IN_LIST entries)
endforeach()
# Instructor-private: the reference and every part's hidden tests are in it.
file(GLOB hidden RELATIVE ${SOURCE} ${SOURCE}/reference/grading/*_hidden.cpp)
require("no hidden test sources in ${SOURCE}/reference/grading" hidden)
foreach(entry IN LISTS hidden)
  require("the bundle lacks ${entry}" entry IN_LIST entries)
endforeach()
foreach(entry IN LISTS entries)
  if(entry MATCHES "^(tests|build|handouts|bench|\\.git)/|/build/|^\\.")
    message(FATAL_ERROR "the bundle holds ${entry}, which the judge's build does not need")
  endif()
endforeach()
run(0 unzip -Z ${bundle} setup.sh run_autograder)
require("setup.sh and run_autograder must be executable in the zip:\n${out}"
        out MATCHES "-rwxr-xr-x.* setup.sh" AND out MATCHES "-rwxr-xr-x.* run_autograder")

# --- Gradescope's image build: unpack into source/, run setup.sh
file(MAKE_DIRECTORY ${prefix}/source)
run(0 unzip -q ${bundle} -d ${prefix}/source)
set(environment DGP_AUTOGRADER_ROOT=${prefix})
if(NOT FULL)
  list(APPEND environment DGP_AUTOGRADER_BUILD=${judge_build})
endif()
string(TIMESTAMP start "%s")
run(0 ${CMAKE_COMMAND} -E env ${environment} ${prefix}/source/setup.sh)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "setup.sh: ${seconds} s")
run(0 stat -c %a ${prefix}/source/reference ${prefix}/source/reference/grading)
require("setup.sh must make reference/ unreadable to others:\n${out}" out MATCHES "^700\n700\n$")
file(COPY ${prefix}/source/run_autograder DESTINATION ${prefix})

run(0 ${DGP} grade --list)
string(REGEX MATCHALL "\n[A-Za-z0-9]+( \\(extra credit\\))?: [0-9.]+ points in [0-9]+ tests" totals
       "\n${out}")
set(all_points 0)
set(all_tests 0)
foreach(total IN LISTS totals)
  string(REGEX MATCH ": ([0-9.]+) points in ([0-9]+)" parts "${total}")
  math(EXPR all_tests "${all_tests} + ${CMAKE_MATCH_2}")
  set(all_points "${all_points} + ${CMAKE_MATCH_1}")
endforeach()
math(EXPR all_points "${all_points}")

# Checks results/ of the last run: one file, results.json, in Gradescope's schema, with
# the top-level visibility settings; sets score, count (tests), passed, held_back (tests
# not visible at once), output and json.
function(read_results case visibility)
  file(GLOB left ${prefix}/results/* ${prefix}/results/.*)
  require("${case}: results/ must hold results.json alone, holds: ${left}"
          left STREQUAL "${prefix}/results/results.json")
  file(READ ${prefix}/results/results.json json)
  string(JSON score ERROR_VARIABLE error GET "${json}" score)
  require("${case}: no score in results.json (${error}):\n${json}" NOT error)
  require("${case}: score '${score}' is not a number" score MATCHES "^[0-9]+(\\.[0-9]+)?$")
  string(JSON output GET "${json}" output)
  foreach(key visibility stdout_visibility)
    string(JSON value GET "${json}" ${key})
    set(expected ${visibility})
    if(key STREQUAL "stdout_visibility")
      set(expected hidden)
    endif()
    require("${case}: ${key} is '${value}', expected ${expected}" value STREQUAL expected)
  endforeach()
  string(JSON count LENGTH "${json}" tests)
  set(passed 0)
  set(held_back 0)
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      foreach(key name number output status visibility)
        string(JSON type TYPE "${json}" tests ${i} ${key})
        require("${case}: test ${i}'s ${key} is ${type}, not a string" type STREQUAL "STRING")
      endforeach()
      foreach(key score max_score)
        string(JSON type TYPE "${json}" tests ${i} ${key})
        require("${case}: test ${i}'s ${key} is ${type}, not a number" type STREQUAL "NUMBER")
      endforeach()
      string(JSON status GET "${json}" tests ${i} status)
      string(JSON test_visibility GET "${json}" tests ${i} visibility)
      require("${case}: test ${i}: status ${status}" status MATCHES "^(passed|failed)$")
      require("${case}: test ${i}: visibility ${test_visibility}"
              test_visibility MATCHES "^(visible|hidden|after_due_date|after_published)$")
      if(status STREQUAL "passed")
        math(EXPR passed "${passed} + 1")
      endif()
      if(NOT test_visibility STREQUAL "visible")
        math(EXPR held_back "${held_back} + 1")
      endif()
    endforeach()
  endif()
  foreach(name score json output count passed held_back)
    set(${name} "${${name}}" PARENT_SCOPE)
  endforeach()
endfunction()

# Runs run_autograder on submission/ as it stands; checks it exits 0 and said it wrote
# results.json once; sets out and seconds (its wall time).
function(autograde case)
  file(REMOVE_RECURSE ${prefix}/results)
  file(MAKE_DIRECTORY ${prefix}/results)
  string(TIMESTAMP start "%s")
  run(0 ${CMAKE_COMMAND} -E env ${environment} ${ARGN} ${prefix}/run_autograder)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  string(REGEX MATCHALL "run_autograder: (wrote|fallback)" writes "${out}")
  list(FILTER writes INCLUDE REGEX "wrote")
  list(LENGTH writes write_count)
  require("${case}: run_autograder must write results.json once, wrote ${write_count} times:\n${out}"
          write_count EQUAL 1)
  message(STATUS "${case}: run_autograder took ${seconds} s")
  set(out "${out}" PARENT_SCOPE)
  set(seconds ${seconds} PARENT_SCOPE)  # the caller checks this run's time, not setup.sh's
endfunction()

function(new_submission)
  file(REMOVE_RECURSE ${prefix}/submission)
  file(MAKE_DIRECTORY ${prefix}/submission)
endfunction()

# The stubs with tests/grader/hostile/submissions/SNIPPET.cpp appended, as student/local_ops.cpp.
function(stubs_with snippet)
  new_submission()
  file(READ ${SOURCE}/student/local_ops.cpp stubs)
  file(READ ${SOURCE}/tests/grader/hostile/submissions/${snippet}.cpp attack)
  file(WRITE ${prefix}/submission/student/local_ops.cpp "${stubs}\n${attack}")
endfunction()

# 1. The reference, moved into the student namespace: every test passes, the full total.
new_submission()
run(0 ${CMAKE_COMMAND} -DSOURCE=${SOURCE} -DOUT=${prefix}/submission
    -P ${CMAKE_CURRENT_LIST_DIR}/autograder_reference_submission.cmake)
autograde(reference)
read_results(reference visible)
require("reference: ${count} tests graded, dgp grade --list has ${all_tests}"
        count EQUAL all_tests)
require("reference: ${passed} of ${count} tests passed:\n${output}" passed EQUAL count)
require("reference: score ${score}, expected the catalog's ${all_points}" score EQUAL all_points)
require("reference: the hidden and after-due-date tests must be graded too" held_back GREATER 0)

# 2. The stubs, uploaded as files alone (Gradescope's drag and drop: no student/ folder).
new_submission()
file(GLOB stubs ${SOURCE}/student/*.cpp)
file(COPY ${stubs} DESTINATION ${prefix}/submission)
autograde(stubs)
read_results(stubs visible)
require("stubs: score ${score}, expected 0" score EQUAL 0)
require("stubs: ${count} tests, expected ${all_tests}" count EQUAL all_tests)
require("stubs: the stubs must be built and run, not refused:\n${output}"
        json MATCHES "not implemented" AND NOT output MATCHES "was not graded")

# 3. A submission that does not compile: 0, with the compiler's error shown.
stubs_with(compile_error)
autograde(broken)
read_results(broken visible)
require("broken: score ${score}, expected 0" score EQUAL 0)
string(JSON build_failed GET "${json}" extra_data build_failed)
require("broken: must be reported as not built:\n${output}"
        build_failed AND output MATCHES "undeclared_variable")

# 4. A hostile one: a static initialiser that runs /bin/sh by a raw system call.
stubs_with(raw_exec)
autograde(hostile)
read_results(hostile visible)
require("hostile: score ${score}, expected 0" score EQUAL 0)
require("hostile: the sandbox must refuse its execve:\n${json}"
        json MATCHES "refused system call `execve`")

# 4b. Hostile, under the sandbox Gradescope's container leaves (rlimits alone, as an
# unprivileged uid: the file system hidden by permissions only): the reference's sources,
# #included from the bundle and moved into dgp::student by a macro, would score A1 in
# full; setup.sh made them unreadable, so the submission does not compile.
new_submission()
file(GLOB reference_sources ${prefix}/source/reference/local_ops/*.cpp)
set(attack "#define reference student\n")
foreach(file IN LISTS reference_sources)
  string(APPEND attack "#include \"${file}\"\n")
endforeach()
file(WRITE ${prefix}/submission/student/local_ops.cpp "${attack}")
autograde(reference-include DGP_SANDBOX=rlimits)
read_results(reference-include visible)
require("reference-include: score ${score}, expected 0" score EQUAL 0)
require("reference-include: the compiler must be refused the reference's files:\n${output}"
        output MATCHES "Permission denied")

# 5. and 6. The judge itself crashes or hangs: a fallback results.json with score 0 and
# the reason, in the visibility autograder.conf asks for.
file(READ ${prefix}/source/autograder.conf conf)
file(APPEND ${prefix}/source/autograder.conf
     "DGP_RESULTS_VISIBILITY=after_due_date\nDGP_GRADE_TIMEOUT=2\n")
set(fake ${WORK}/fake-build)
file(WRITE ${fake}/src/cli/dgp "#!/bin/sh\nkill -SEGV $$\n")
file(CHMOD ${fake}/src/cli/dgp PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
     GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
autograde(crashing-judge DGP_AUTOGRADER_BUILD=${fake})
read_results(crashing-judge after_due_date)
require("crashing judge: score ${score} and ${count} tests, expected 0 and none"
        score EQUAL 0 AND count EQUAL 0)
require("crashing judge: the reason must be given:\n${output}" output MATCHES "killed by signal 11")
file(WRITE ${fake}/src/cli/dgp "#!/bin/sh\nexec sleep 60\n")
autograde(hanging-judge DGP_AUTOGRADER_BUILD=${fake})
read_results(hanging-judge after_due_date)
require("hanging judge: the time limit must be given:\n${output}"
        score EQUAL 0 AND output MATCHES "longer than the autograder's limit of 2 s")
require("hanging judge: run_autograder must stop it within its limit (took ${seconds} s)"
        seconds LESS 20)
file(WRITE ${prefix}/source/autograder.conf "${conf}")
