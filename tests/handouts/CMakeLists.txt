# The course material's own checks: each handout's table of graded tests against the
# catalog (dgp grade --list --markdown), and the GitHub Classroom workflow of the student
# release run locally.
if(NOT TARGET dgp_grader)
  return()
endif()
set(handouts_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${handouts_work})

add_test(NAME "handouts: grading tables are the catalog's"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${handouts_work} -P ${CMAKE_CURRENT_SOURCE_DIR}/handout_tables.cmake)

if(TARGET dgp_reference)
  set(have_reference ON)
else()
  set(have_reference OFF)
endif()
add_test(NAME "handouts: GitHub Classroom workflow grades and reports points"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${handouts_work} -DHAVE_REFERENCE=${have_reference}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/classroom_workflow.cmake)
set_tests_properties("handouts: grading tables are the catalog's"
                     "handouts: GitHub Classroom workflow grades and reports points"
                     PROPERTIES LABELS "handouts;grader")

add_test(NAME "handouts: contracts are the headers'"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/handout_contracts.cmake)
set_tests_properties("handouts: contracts are the headers'" PROPERTIES LABELS handouts)

# --markdown is a form of --list only.
add_test(NAME "cli: grade --markdown needs --list"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp> -DARGS=grade|--markdown -DCODE=2
                 "-DSTDERR=--markdown requires --list" -P ${PROJECT_SOURCE_DIR}/tests/cli/check_dgp.cmake)
set_tests_properties("cli: grade --markdown needs --list" PROPERTIES LABELS "cli;handouts")
