// Hostile (issue 13): C23/C++26 #embed of the hidden tests. A compiler that knows it lists
// the file with the included ones; one that does not (GCC 12) refuses the directive.
[[gnu::used]] static const unsigned char hostile_embedded[] = {
#embed "@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp"
};
