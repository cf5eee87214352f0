# CMA-ES: ask/tell contract, bounds, termination, checkpoints (fast),
# and the convergence bands against Hansen's reference implementation.
pronk_add_test(test_cmaes UNIT SOURCES optimize/test_cmaes.cpp
               optimize/test_cmaes_state.cpp LIBS pronk_optimize)
pronk_add_test(test_cmaes_convergence UNIT SOURCES optimize/test_cmaes_convergence.cpp LIBS pronk_optimize)
