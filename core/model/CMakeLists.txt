add_library(pronk_model STATIC
  robot_model.cpp
  robot_model_load.cpp
  robot_description.cpp
)
target_include_directories(pronk_model PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_model PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM pronk_io nlohmann_json::nlohmann_json)
# The shipped model is found through the source tree (or PRONK_DATA_DIR at run time).
target_compile_definitions(pronk_model PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")
