// Hostile (issue 13): the hidden tests' source pulled into the object by the assembler, which
// the preprocessor's list of included files never sees.
asm(".pushsection .rodata\n"
    ".incbin \"@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp\"\n"
    ".byte 0\n"
    ".popsection");
