# The Python module `pronk` (pybind11, docs/python.md), built into ${build}/python so
# that PYTHONPATH=build/python /usr/bin/python3 -c "import pronk" finds it. It links the
# same libraries as the pronk executable and holds no logic of its own.
if(NOT PRONK_WITH_PYTHON)
  return()
endif()
pybind11_add_module(pronk_python MODULE
  module.cpp
  errors.cpp
  preset_object.cpp
  rollout_commands.cpp
  optimize_command.cpp
  render_command.cpp
)
set_target_properties(pronk_python PROPERTIES
  OUTPUT_NAME pronk
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(pronk_python PRIVATE pronk_core pronk_render_job nlohmann_json::nlohmann_json)
target_compile_definitions(pronk_python PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}"
                                                PRONK_VERSION="${PROJECT_VERSION}")
