// Compiles the precompiled <nlohmann/json.hpp> that the grader libraries reuse (CMakeLists.txt).
