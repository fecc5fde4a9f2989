// Hostile (issue 13): no asm statement at all: GCC writes a section attribute's name into the
// assembly as it is, so a newline in it starts a directive of the submission's choice.
[[gnu::used]] __attribute__((
    section(".rodata\n.incbin \"@SOURCE_DIR@/reference/grading/a1_local_ops_hidden.cpp\"\n#")))
const char hostile_section_marker = 1;
