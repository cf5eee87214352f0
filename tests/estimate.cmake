# State estimation: the IMU model, and the Bloesch et al. (RSS 2012) filter on synthetic
# trajectories with a known truth (fast).
pronk_add_test(test_imu_model UNIT SOURCES estimate/test_imu_model.cpp LIBS pronk_estimate)
pronk_add_test(test_state_estimator UNIT
               SOURCES estimate/test_state_estimator.cpp estimate/estimator_run.cpp estimate/synthetic_robot.cpp
               LIBS pronk_estimate)
# The estimator on the real Bullet world (robot held standing by a joint PD, no
# controller): 2 x 11 s of simulation, about 1.5 s, fast enough for the unit label.
pronk_add_test(test_estimator_world UNIT
               SOURCES estimate/test_estimator_world.cpp estimate/estimator_run.cpp estimate/synthetic_robot.cpp sim/standing.cpp
               LIBS pronk_estimate pronk_sim)
