# pronk_control: virtual model control, force distribution and its QP solvers, leg
# control, contact state machine, Controller. Ipopt stays private: it is only the
# reference force solver and no public header mentions it.
add_library(pronk_control STATIC
  active_set_qp.cpp
  force_distribution.cpp
  ipopt_force_solver.cpp
)
target_include_directories(pronk_control PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_control
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT
)

# The controller around the force distribution: virtual model, contact state machine,
# leg control and the Controller that ties them to the motion generator.
target_sources(pronk_control PRIVATE
  virtual_model.cpp
  contact_state.cpp
  leg_control.cpp
  controller.cpp
)
target_link_libraries(pronk_control PUBLIC pronk_model pronk_motion pronk_gait)
