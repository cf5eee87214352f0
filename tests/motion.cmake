# Motion generation: RBF curves, foot placement and swing path, CoM target, hip heights,
# and the MotionGenerator.
pronk_add_test(test_motion UNIT SOURCES motion/test_rbf.cpp motion/test_foot_placement.cpp
               motion/test_motion_generator.cpp LIBS pronk_motion pronk_model)
