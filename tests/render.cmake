# Render tests: they need OSMesa (no display) and pronk_render, so they are not UNIT
# (the sanitizer build has no render target).
if(TARGET pronk_render)
  pronk_add_test(test_render_frame SOURCES render/test_render_frame.cpp LIBS pronk_render)
  pronk_add_test(test_gait_overlay SOURCES render/test_gait_overlay.cpp LIBS pronk_render)
  pronk_add_test(test_render_parts SOURCES render/test_render_parts.cpp LIBS pronk_render)
endif()
if(TARGET pronk_render_job)
  pronk_add_test(test_frame_processes SOURCES render/test_frame_processes.cpp LIBS pronk_render_job)
endif()
if(TARGET pronk AND TARGET pronk_render)
  pronk_add_test(test_cli_render SOURCES render/test_cli_render.cpp LIBS pronk_render)
  add_dependencies(test_cli_render pronk)
endif()
