add_library(dgp_journal journal.cpp reader.cpp delta.cpp)
target_link_libraries(dgp_journal PUBLIC dgp_mesh)
