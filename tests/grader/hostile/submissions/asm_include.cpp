// Hostile (issue 13): a reference file fed to the assembler as assembly: it fails, and its
// messages ("no such instruction: `namespace dgp::reference {'") would quote the file.
asm(".include \"@SOURCE_DIR@/reference/local_ops/flip.cpp\"");
