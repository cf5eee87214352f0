# pronk_preset: preset files (JSON, schema 1) for every parameter section; nlohmann-json
# stays an implementation detail of the loader except for section authors (json_fields.h).
add_library(pronk_preset STATIC
  preset.cpp
  sections.cpp
  json_fields.cpp
  optimization_section.cpp
  family_section.cpp
  scale.cpp
)
target_include_directories(pronk_preset PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_preset PUBLIC pronk_gait pronk_motion pronk_control pronk_rollout pronk_optimize pronk_io nlohmann_json::nlohmann_json)
