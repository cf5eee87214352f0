find_package(CLI11 REQUIRED)

# `pronk render`'s body, shared with the Python module (python/): options checked, frames
# rendered and written.
add_library(pronk_render_job STATIC
  frame_drawer.cpp
  frame_process.cpp
  frame_wire.cpp
  frame_workers.cpp
  render_job.cpp
  render_source.cpp
)
target_include_directories(pronk_render_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pronk_render_job PUBLIC pronk_core pronk_render)
target_compile_definitions(pronk_render_job PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")

# The command-line front end: one file per subcommand (cli_<name>.cpp), each
# exporting add_<name>_command(CLI::App&), registered in main.cpp.
add_executable(pronk
  main.cpp
  cli_info.cpp
  cli_eval.cpp
  cli_stress.cpp
  cli_optimize.cpp
  cli_plot.cpp
  cli_atlas.cpp
  imgui_png.cpp
  cli_new.cpp
  cli_gait.cpp
  cli_render.cpp
  cli_gui.cpp
  farm.cpp
)
target_include_directories(pronk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pronk PRIVATE pronk_core pronk_mpi_job CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(pronk PRIVATE pronk_render pronk_render_job)
add_subdirectory(gui)
target_link_libraries(pronk PRIVATE pronk_gui)
target_compile_definitions(pronk PRIVATE PRONK_VERSION="${PROJECT_VERSION}"
                                         PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")
