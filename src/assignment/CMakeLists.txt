set(DGP_DEFAULT_TRACK "student" CACHE STRING "Track that tests and dgp use by default (student|reference)")
set_property(CACHE DGP_DEFAULT_TRACK PROPERTY STRINGS student reference)

add_library(dgp_assignment track.cpp)
target_link_libraries(dgp_assignment PUBLIC dgp_mesh dgp_journal)
target_compile_definitions(dgp_assignment PRIVATE DGP_DEFAULT_TRACK="${DGP_DEFAULT_TRACK}")
