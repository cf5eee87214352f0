# pronk_gui_logic: the GUI's state and background runs with no window, GL or ImGui: the
# optimizer and stress runs in their threads, the live simulation and its signals, gait
# dragging and the input queue. The ThreadSanitizer build (PRONK_TSAN) builds only this.
add_library(pronk_gui_logic STATIC
  gait_drag.cpp
  optimizer_runner.cpp
  stress_runner.cpp
  signal_history.cpp
  live_sim.cpp
  input_queue.cpp
)
# "gui/gait_drag.h" from app/.
target_include_directories(pronk_gui_logic PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(pronk_gui_logic PUBLIC pronk_core)
if(PRONK_TSAN)
  return()
endif()

# pronk_gui: the interactive GUI (GLFW + Dear ImGui). Everything but gui_window.cpp runs
# without a window system, so the headless tests drive the same code in an OSMesa context.
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
set(IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends)

add_library(pronk_gui STATIC
  camera_control.cpp
  scene_view.cpp
  plot_widget.cpp
  gait_editor.cpp
  layout.cpp
  gui_style.cpp
  draw_data_merge.cpp
  imgui_input.cpp
  gui_app.cpp
  panel_main.cpp
  panel_params.cpp
  panel_viewport.cpp
  panel_gait.cpp
  panel_sim.cpp
  panel_optimizer.cpp
  panel_stress.cpp
  panel_plots.cpp
  glfw_input.cpp
  gui_window.cpp
  ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
)
set_source_files_properties(${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(pronk_gui PUBLIC pronk_gui_logic pronk_core pronk_render PRIVATE PkgConfig::GLFW)
