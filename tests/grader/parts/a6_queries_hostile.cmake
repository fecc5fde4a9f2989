# A6x's hostile submission: the stubs of student/queries.cpp plus a helper that answers
# §7.1 with the framework's exact test (hostile/submissions/a6_framework_call.cpp). The
# symbol check must refuse it: no A6x points, and the reason names the call.
# Run as: cmake -DDGP=... -DSOURCE_DIR=... -DWORK=... -P a6_queries_hostile.cmake
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
file(READ ${SOURCE_DIR}/student/queries.cpp stubs)
file(READ ${SOURCE_DIR}/tests/grader/hostile/submissions/a6_framework_call.cpp borrowed)
file(WRITE ${WORK}/student/queries.cpp "${stubs}\n${borrowed}")
execute_process(COMMAND ${DGP} grade --submission ${WORK} --only A6x.triangles.*
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE code)
set(expected
    "student/queries.cpp calls dgp::query::triangles_intersect\\("
    "student/queries.cpp must solve its part itself, without the framework's dgp::query"
    "A6x.triangles.random +0/2 +did not compile"
    "A6x total +0/[0-9]+ ")
foreach(pattern IN LISTS expected)
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "dgp grade (exit ${code}) does not print /${pattern}/:\n${out}\n${err}")
  endif()
endforeach()
