# pronk_gait: the APS gait pattern (Section II-A). Standard library only; the Eigen-free
# base of the motion generator and the GUI's gait diagram.
add_library(pronk_gait STATIC
  aps.cpp
  schedule.cpp
  diagram.cpp
  contact_strip.cpp
  classify.cpp
  transition.cpp
  patterns.cpp
)
target_include_directories(pronk_gait PUBLIC ${PROJECT_SOURCE_DIR}/core)
