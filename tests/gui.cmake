# The GUI's window-free logic (pronk_gui_logic): its background runs are threaded, so the
# TSan build runs these too.
if(TARGET pronk_gui_logic)
  pronk_add_test(test_gui_logic TSAN
    SOURCES gui/test_gait_drag.cpp gui/test_edit_history.cpp gui/test_live_sim.cpp gui/test_optimizer_runner.cpp
            gui/test_stress_runner.cpp
    LIBS pronk_gui_logic)
endif()
# GUI tests (not UNIT: they need pronk_render's OSMesa and the GUI library). The headless
# ones drive the real ImGui UI in an OSMesa context; the smoke test opens the real window
# under Xvfb.
if(TARGET pronk_gui)
  # The input queue itself is window-free, but the test also feeds a frame into ImGui.
  pronk_add_test(test_gui_input SOURCES gui/test_input_queue.cpp LIBS pronk_gui)
  pronk_add_test(test_gui_headless SOURCES gui/headless_gui.cpp gui/test_gui_headless.cpp gui/test_gui_fast_input.cpp
    LIBS pronk_gui)
  pronk_add_test(test_gui_stress SOURCES gui/headless_gui.cpp gui/test_gui_stress.cpp LIBS pronk_gui)
  pronk_add_test(test_gui_plots_export SOURCES gui/headless_gui.cpp gui/test_gui_plots_export.cpp LIBS pronk_gui)
  # A few thousand seeded random events on the real UI; gui_monkey_soak is its 10-minute
  # soak with the optimizer running (run by hand, not by CTest).
  pronk_add_test(test_gui_monkey SOURCES gui/headless_gui.cpp gui/monkey.cpp gui/test_gui_monkey.cpp LIBS pronk_gui
                 TIMEOUT 600)
  add_executable(gui_monkey_soak gui/headless_gui.cpp gui/monkey.cpp gui/monkey_soak.cpp)
  target_link_libraries(gui_monkey_soak PRIVATE pronk_gui GTest::gtest)
  target_include_directories(gui_monkey_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(gui_monkey_soak PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")
  # Saving into a read-only folder or onto a full disk (tmpfs mounts: needs root).
  pronk_add_test(test_gui_save_faults SOURCES gui/headless_gui.cpp gui/test_gui_save_faults.cpp LIBS pronk_gui)
endif()
if(TARGET pronk)
  pronk_add_test(test_gui_smoke SOURCES gui/test_gui_smoke.cpp LIBS pronk_render)
  add_dependencies(test_gui_smoke pronk)
endif()
