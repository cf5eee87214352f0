# pronk_rollout: the closed loop (World + sensor model + Controller) stepped in time, the
# setup that defines it, fall detection, and the metrics a roll-out reports.
add_library(pronk_rollout STATIC
  setup.cpp
  sensor.cpp
  onboard_sensing.cpp
  fall.cpp
  simulation.cpp
  metrics.cpp
  robot_limits.cpp
  scenario.cpp
  batch.cpp
  stress.cpp
  trace.cpp
  transition_report.cpp
  gait_classes.cpp
  gait_family.cpp
)
target_include_directories(pronk_rollout PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_rollout PUBLIC pronk_sim pronk_actuate pronk_estimate pronk_control pronk_motion pronk_gait pronk_random)
target_link_libraries(pronk_rollout PRIVATE TBB::tbb pronk_io)
