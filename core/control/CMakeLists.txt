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
