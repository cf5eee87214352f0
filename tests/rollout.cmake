# Closed-loop locomotion (slow: several seconds of simulated walking each).
pronk_add_test(test_locomotion SOURCES rollout/test_locomotion.cpp LIBS pronk_rollout)
pronk_add_test(test_presets SOURCES rollout/test_presets.cpp LIBS pronk_rollout pronk_preset)
# Under TSan only the suite runs (1 and 2 threads, progress, stop); the single scenarios
# run on the test's own thread.
pronk_add_test(test_stress TSAN SOURCES rollout/test_stress.cpp LIBS pronk_rollout pronk_preset pronk_optimize
               TSAN_FILTER "StressSuite.*")
pronk_add_test(test_metrics UNIT SOURCES rollout/test_metrics.cpp LIBS pronk_rollout)
pronk_add_test(test_trace SOURCES rollout/test_trace.cpp LIBS pronk_rollout pronk_preset pronk_io)
pronk_add_test(test_transition_report UNIT SOURCES rollout/test_transition_report.cpp LIBS pronk_rollout)
pronk_add_test(test_gait_classes UNIT SOURCES rollout/test_gait_classes.cpp LIBS pronk_rollout)
pronk_add_test(test_gait_family UNIT SOURCES rollout/test_gait_family.cpp LIBS pronk_rollout)
pronk_add_test(test_gait_change SOURCES rollout/test_gait_change.cpp LIBS pronk_rollout pronk_preset pronk_command)
