# Part A6's `dgp replay` through the binary (tests/grader/core.cmake).
dgp_grader_replay_tests(A6 ON_REFERENCE A6.triangle.random STDOUT_REFERENCE "answered 300 of 300 queries\npassed"
                        ON_STUBS A6.bvh.structure STDOUT_STUBS "FAILED: not implemented")
