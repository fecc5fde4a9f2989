# The broken-variants check (issue 4, "done means"): every row of variants.cmake becomes a
# runner built from the reference, rewritten into the student namespace, with that row's
# one mutation; "variants: ID loses points" grades it and lists the tests that caught it.
# "variants: unmutated copy scores full marks" shows that the mutation, not the plumbing,
# loses the points. Instructor tree only (it needs reference/).
# They test the catalog, not memory safety, so the sanitizer build skips them by default
# (50 more runners to link and grade); -DDGP_GRADER_VARIANTS=ON there too to run them.
if(DGP_SANITIZE)
  set(variants_default OFF)
else()
  set(variants_default ON)
endif()
option(DGP_GRADER_VARIANTS "Build and grade the broken reference variants" ${variants_default})
if(NOT DGP_GRADER_VARIANTS OR NOT TARGET dgp_reference OR NOT TARGET dgp_runner_main
   OR NOT TARGET dgp)
  return()
endif()

set(variant_dir ${CMAKE_CURRENT_BINARY_DIR}/variants)
set(variant_reference ${PROJECT_SOURCE_DIR}/reference)
# Every reference source of the side's library (not its registrar), and every header
# beside them: a file added to the reference is copied too.
get_target_property(variant_sources dgp_reference SOURCES)
set(variant_files)
foreach(source IN LISTS variant_sources)
  cmake_path(IS_PREFIX variant_reference "${source}" NORMALIZE is_reference)
  if(is_reference)
    file(RELATIVE_PATH relative ${variant_reference} ${source})
    list(APPEND variant_files ${relative})
  endif()
endforeach()
file(GLOB variant_headers RELATIVE ${variant_reference} CONFIGURE_DEPENDS ${variant_reference}/*.h
     ${variant_reference}/*/*.h)
list(FILTER variant_headers EXCLUDE REGEX "^grading/")
list(APPEND variant_files ${variant_headers})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_LIST_DIR}/variants.cmake)

# Writes `content` to `path` only when it differs, so a re-configure rebuilds nothing.
function(dgp_variant_write path content)
  if(EXISTS ${path})
    file(READ ${path} old)
    if(old STREQUAL content)
      return()
    endif()
  endif()
  file(WRITE ${path} "${content}")
endfunction()

# reference/FILE's text moved into dgp::student, where the track registrar looks. Stops
# when the reference spells its namespace in a way this rewrite does not know.
function(dgp_variant_student out file text)
  string(FIND "${text}" "namespace dgp::reference" at)
  if(at EQUAL -1 AND file MATCHES "\\.cpp$")
    message(FATAL_ERROR "variants: reference/${file} no longer opens 'namespace dgp::reference'; "
                        "update the rewrite in ${CMAKE_CURRENT_LIST_FILE}")
  endif()
  string(REPLACE "namespace dgp::reference" "namespace dgp::student" text "${text}")
  string(REPLACE "reference::" "student::" text "${text}")
  if(text MATCHES "namespace reference|reference::")
    message(FATAL_ERROR "variants: reference/${file} names its namespace in a way the rewrite "
                        "into dgp::student misses; update ${CMAKE_CURRENT_LIST_FILE}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The unmutated copy, once; each file is its own object library so that a variant links
# all but the one it replaces.
foreach(file IN LISTS variant_files)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${variant_reference}/${file})
  file(READ ${variant_reference}/${file} text)
  dgp_variant_student(text ${file} "${text}")
  dgp_variant_write(${variant_dir}/base/${file} "${text}")
  if(file MATCHES "\\.cpp$")
    string(MAKE_C_IDENTIFIER ${file} stem)
    add_library(dgp_variant_base_${stem} OBJECT ${variant_dir}/base/${file})
    target_compile_options(dgp_variant_base_${stem} PRIVATE
                           -include ${PROJECT_SOURCE_DIR}/src/assignment/track.h)
    target_link_libraries(dgp_variant_base_${stem} PUBLIC dgp_assignment)
  endif()
endforeach()
# The student side's registrar, for the copies' dgp::student functions.
add_library(dgp_variant_side OBJECT ${PROJECT_SOURCE_DIR}/src/assignment/track_side.cpp)
target_compile_definitions(dgp_variant_side PRIVATE DGP_TRACK_SIDE=student)
target_compile_options(dgp_variant_side PRIVATE -include ${PROJECT_SOURCE_DIR}/src/assignment/track.h)
target_link_libraries(dgp_variant_side PUBLIC dgp_assignment)

# dgp-variant-ID: a runner like dgp-runner, with `mutated` (a path, or "" for none) in
# place of base/FILE; and dgp-variant-ID-reference-ops, the same objects with the
# reference's local operations, where grade runs the tests on them (prerequisite
# independence: a broken split of the variant's must not reach them).
function(dgp_variant_runner id file mutated)
  set(objects)
  foreach(other IN LISTS variant_files)
    if(other MATCHES "\\.cpp$" AND NOT other STREQUAL file)
      string(MAKE_C_IDENTIFIER ${other} stem)
      list(APPEND objects dgp_variant_base_${stem})
    endif()
  endforeach()
  if(mutated)
    add_library(dgp_variant_${id} OBJECT ${mutated})
    cmake_path(GET file PARENT_PATH part)  # the part's folder holds its headers (helpers.h)
    target_include_directories(dgp_variant_${id} PRIVATE ${variant_dir}/base/${part})
    target_compile_options(dgp_variant_${id} PRIVATE
                           -include ${PROJECT_SOURCE_DIR}/src/assignment/track.h)
    target_link_libraries(dgp_variant_${id} PUBLIC dgp_assignment)
    list(APPEND objects dgp_variant_${id})
  endif()
  add_executable(dgp-variant-${id} $<TARGET_OBJECTS:dgp_runner_main>)
  target_link_libraries(dgp-variant-${id} PRIVATE ${objects} dgp_variant_side dgp_grader_runner)
  add_executable(dgp-variant-${id}-reference-ops $<TARGET_OBJECTS:dgp_runner_main>)
  target_link_libraries(dgp-variant-${id}-reference-ops PRIVATE ${objects} dgp_variant_side
                        dgp_reference_local_ops dgp_grader_runner)
  set_target_properties(dgp-variant-${id} dgp-variant-${id}-reference-ops PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${variant_dir}/bin)
endfunction()

# kind: "full" (must score full marks) or "partial" (must lose points).
function(dgp_variant_test id kind what only)
  set(name "variants: ${id} loses points")
  if(kind STREQUAL "full")
    set(name "variants: ${id} scores full marks")
  endif()
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp>
                   -DRUNNER=$<TARGET_FILE:dgp-variant-${id}> -DID=${id} -DWHAT=${what} -DONLY=${only}
                   -DEXPECT=${kind} -DWORK=${variant_dir}/work/${id}
                   -P ${CMAKE_CURRENT_LIST_DIR}/grade_variant.cmake)
  set_tests_properties("${name}" PROPERTIES LABELS grader)
endfunction()

# One row of variants.cmake: check and apply the mutation, then the runner and its test.
function(dgp_variant id)
  cmake_parse_arguments(PARSE_ARGV 1 V "" "FILE;ONLY;FIND;REPLACE;WHAT" "")
  if(NOT V_FILE IN_LIST variant_files OR NOT V_FILE MATCHES "\\.cpp$" OR V_FIND STREQUAL "")
    message(FATAL_ERROR "variants: ${id}: FILE must be one of ${variant_files} (a .cpp) and "
                        "FIND must not be empty")
  endif()
  file(READ ${variant_reference}/${V_FILE} text)
  string(FIND "${text}" "${V_FIND}" first)
  string(FIND "${text}" "${V_FIND}" last REVERSE)
  if(first EQUAL -1)
    message(FATAL_ERROR "variants: ${id}: the text to mutate is no longer in reference/${V_FILE}"
                        " (was the reference changed?); update ${CMAKE_CURRENT_LIST_DIR}/variants.cmake."
                        " Text:\n${V_FIND}")
  elseif(NOT first EQUAL last)
    message(FATAL_ERROR "variants: ${id}: the text to mutate occurs more than once in "
                        "reference/${V_FILE}; make it unique. Text:\n${V_FIND}")
  endif()
  string(REPLACE "${V_FIND}" "${V_REPLACE}" text "${text}")
  dgp_variant_student(text ${V_FILE} "${text}")
  dgp_variant_write(${variant_dir}/${id}/${V_FILE} "${text}")
  dgp_variant_runner(${id} ${V_FILE} ${variant_dir}/${id}/${V_FILE})
  dgp_variant_test(${id} partial "${V_WHAT}" "${V_ONLY}")
  set_property(GLOBAL APPEND PROPERTY DGP_VARIANTS ${id})
endfunction()

dgp_variant_runner(unmutated "" "")
dgp_variant_test(unmutated full "the reference, rewritten into the student namespace" "")
include(${CMAKE_CURRENT_LIST_DIR}/variants.cmake)
get_property(variants GLOBAL PROPERTY DGP_VARIANTS)
list(LENGTH variants count)
if(count LESS 50)
  message(FATAL_ERROR "variants: ${count} variants in variants.cmake; one per refusal rule and "
                      "per \"fix the halfedge of\" statement makes at least 50")
endif()
# Prerequisite independence: a variant whose split leaves a quad loses A1's points, not A2's.
if(NOT "split_one_side" IN_LIST variants)
  message(FATAL_ERROR "variants: the prerequisite check needs the split_one_side variant")
endif()
add_test(NAME "variants: split_one_side loses A1's points, not A2's"
         COMMAND ${CMAKE_COMMAND} -DDGP=$<TARGET_FILE:dgp>
                 -DRUNNER=$<TARGET_FILE:dgp-variant-split_one_side> -DID=split_one_side
                 -DWORK=${variant_dir}/prerequisite/split_one_side
                 -P ${CMAKE_CURRENT_LIST_DIR}/prerequisite_variant.cmake)
set_tests_properties("variants: split_one_side loses A1's points, not A2's" PROPERTIES
                     LABELS grader)
# After every variant's own test: the whole kill table in one log.
set(variant_tests)
foreach(id IN LISTS variants)
  list(APPEND variant_tests "variants: ${id} loses points")
endforeach()
string(REPLACE ";" "," variant_ids "${variants}")
add_test(NAME "variants: kill table"
         COMMAND ${CMAKE_COMMAND} -DWORK=${variant_dir}/work -DIDS=${variant_ids}
                 -P ${CMAKE_CURRENT_LIST_DIR}/kill_table.cmake)
set_tests_properties("variants: kill table" PROPERTIES LABELS grader DEPENDS "${variant_tests}")
