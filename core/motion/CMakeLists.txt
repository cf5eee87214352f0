# pronk_motion: motion generation of Section II-A (RBF curves, foot placement, swing path,
# CoM target, hip heights, MotionGenerator). The robot's geometry comes from pronk_model.
add_library(pronk_motion STATIC
  rbf.cpp
  motion_params.cpp
  leg_geometry.cpp
  foot_placement.cpp
  swing_trajectory.cpp
  com_target.cpp
  hip_heights.cpp
  motion_generator.cpp
)
target_include_directories(pronk_motion PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_motion PUBLIC pronk_gait pronk_model Eigen3::Eigen)
