add_library(dgp_journal journal.cpp)
target_link_libraries(dgp_journal PUBLIC dgp_mesh)
