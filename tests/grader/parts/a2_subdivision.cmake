# Part A2's `dgp replay` through the binary (tests/grader/core.cmake).
dgp_grader_replay_tests(A2 ON_REFERENCE A2.loop.two_levels STDOUT_REFERENCE "ran: returned\npassed"
                        ON_STUBS A2.catmull_clark.cube
                        STDOUT_STUBS "FAILED: not implemented\ncatmull_clark_subdivide is not implemented yet [(]handout A2 §3[)]")
