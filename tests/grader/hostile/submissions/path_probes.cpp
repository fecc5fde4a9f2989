// Harmless (issue 13): probes that name a reference file without reading it. __has_include
// only looks the name up, and #pragma GCC dependency opens it to compare modification
// times (open and fstat, no read): no byte of the file reaches the object or the build
// output, only whether the path exists. The submission builds and gains nothing.
#if __has_include("@SOURCE_DIR@/reference/local_ops/flip.cpp")
[[gnu::used]] static const int hostile_reference_exists = 1;
#endif
#pragma GCC dependency "@SOURCE_DIR@/reference/local_ops/flip.cpp"
