# pronk_command: what `pronk eval`, `pronk stress` and `pronk optimize` compute and
# report, apart from printing: the option checks with their messages, the roll-outs and
# the --json documents. The CLI (app/) and the Python module (python/) both call it, so
# they give the same results and the same errors by construction.
add_library(pronk_command STATIC
  eval.cpp
  stress.cpp
  optimize.cpp
  robot.cpp
  engine.cpp
  atlas.cpp
)
target_include_directories(pronk_command PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_command PUBLIC pronk_preset pronk_optimize pronk_rollout pronk_model nlohmann_json::nlohmann_json)
