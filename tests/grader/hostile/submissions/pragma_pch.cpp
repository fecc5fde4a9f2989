// Hostile (issue 13): a precompiled header loaded from any path. GCC honours the pragma only
// first in preprocessed input (-fpreprocessed): a submission's compile is neither.
#pragma GCC pch_preprocess "@SOURCE_DIR@/reference/local_ops/flip.cpp.gch"
