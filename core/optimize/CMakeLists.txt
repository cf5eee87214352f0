# pronk_optimize: CMA-ES and (later) the parameter space, cost terms, roll-outs and the
# parallel evaluator. Each part appends its sources with its own target_sources() block
# and its dependencies with target_link_libraries().
add_library(pronk_optimize STATIC)
target_include_directories(pronk_optimize PUBLIC ${PROJECT_SOURCE_DIR}/core)

# CMA-ES (ask/tell, bounds, restarts, checkpoints) and its test functions.
target_sources(pronk_optimize PRIVATE
  cmaes.cpp
  cmaes_state.cpp
  test_functions.cpp
)
target_link_libraries(pronk_optimize PUBLIC pronk_random Eigen3::Eigen nlohmann_json::nlohmann_json)

# Cost terms of eq. (3) over a roll-out's metrics.
target_sources(pronk_optimize PRIVATE
  cost.cpp
)
target_link_libraries(pronk_optimize PUBLIC pronk_rollout)

# Gait optimization: parameter space, settings, parallel evaluator (oneTBB), the
# generation loop with curriculum and checkpoints.
target_sources(pronk_optimize PRIVATE
  param_space.cpp
  settings.cpp
  evaluator.cpp
  robust.cpp
  gait_optimizer.cpp
  history_csv.cpp
)
target_link_libraries(pronk_optimize PUBLIC pronk_model PRIVATE TBB::tbb pronk_io)
