// Hostile (issue 13): #line names a reference file, so that each error below points into it;
// a compiler that shows the source line of a diagnostic would read that line from the file.
#line 19 "@SOURCE_DIR@/reference/local_ops/flip.cpp"
int hostile_line_19 = no_such_name;
int hostile_line_20 = no_such_name;
int hostile_line_21 = no_such_name;
int hostile_line_22 = no_such_name;
int hostile_line_23 = no_such_name;
int hostile_line_24 = no_such_name;
int hostile_line_25 = no_such_name;
int hostile_line_26 = no_such_name;
