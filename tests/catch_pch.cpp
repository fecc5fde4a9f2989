// Compiles Catch2's precompiled header, which every test file reuses (tests/CMakeLists.txt).
