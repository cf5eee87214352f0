# Force distribution (eq. 1-2): the Goldfarb-Idnani solver on its own, known answers,
# degenerate cases and a 50-case comparison with Ipopt (fast); no heap use in the
# active-set solve (fast, its own executable because it replaces malloc); and the
# 1000-case Ipopt comparison (slow, ~20 s of CPU: Ipopt takes 6-20 ms per solve here).
pronk_add_test(test_force_distribution UNIT
               SOURCES control/test_active_set_qp.cpp control/test_force_distribution.cpp control/stance_cases.cpp
               LIBS pronk_control pronk_model)
pronk_add_test(test_force_distribution_alloc UNIT
               SOURCES control/test_force_distribution_alloc.cpp control/stance_cases.cpp
               LIBS pronk_control pronk_model)
pronk_add_test(test_force_distribution_ipopt
               SOURCES control/test_force_distribution_ipopt.cpp control/stance_cases.cpp
               LIBS pronk_control pronk_model)
# Virtual model, contact state machine, leg control (fast).
pronk_add_test(test_controller_parts UNIT SOURCES control/test_controller_parts.cpp LIBS pronk_control pronk_model)
# The slippery-ground memory of the whole controller (fast).
pronk_add_test(test_slippery_ground UNIT SOURCES control/test_slippery_ground.cpp LIBS pronk_control pronk_model)
