# CMA-ES: ask/tell contract, bounds, termination, checkpoints (fast),
# and the convergence bands against Hansen's reference implementation.
pronk_add_test(test_cmaes UNIT SOURCES optimize/test_cmaes.cpp
               optimize/test_cmaes_state.cpp LIBS pronk_optimize)
pronk_add_test(test_cmaes_convergence UNIT SOURCES optimize/test_cmaes_convergence.cpp LIBS pronk_optimize)
pronk_add_test(test_param_space UNIT SOURCES optimize/test_param_space.cpp LIBS pronk_optimize)
# A short real optimization with roll-outs on 1 and 2 threads (slow). Under TSan, two
# short runs on 2 threads (one across curriculum stages): the 64-evaluation runs take
# minutes there and add no other threading.
pronk_add_test(test_gait_optimizer TSAN SOURCES optimize/test_gait_optimizer.cpp LIBS pronk_optimize
               TSAN_FILTER "GaitOptimizer.NoCandidate*:GaitOptimizer.Curriculum*")
# The readers of outside data: checkpoints (--resume) and the history CSV (pronk plot),
# with the fuzzer's findings (tests/fuzz/corpus/) as regression inputs.
pronk_add_test(test_checkpoint_file UNIT SOURCES optimize/test_checkpoint_file.cpp LIBS pronk_optimize pronk_preset)
pronk_add_test(test_history_csv UNIT SOURCES optimize/test_history_csv.cpp LIBS pronk_optimize)
