# Foundation benchmarks: the mesh core side by side with OpenMesh (run them with bench/run.sh).
add_executable(dgp_bench_foundation
  foundation.cpp
  fixtures.cpp
  datasets.cpp
  ours_side.cpp
  openmesh_side.cpp
)
target_link_libraries(dgp_bench_foundation PRIVATE dgp_mesh benchmark::benchmark OpenMeshCore)
# GCC 12 reports OpenMesh's VectorT (default-constructed uninitialised, by design) as
# maybe-uninitialized when its property code is inlined into ours under the sanitizers.
target_compile_options(dgp_bench_foundation PRIVATE
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
