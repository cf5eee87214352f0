# APS gait pattern: validation, schedule and clock, classification, diagram and the
# measured contact strip.
pronk_add_test(test_gait UNIT SOURCES gait/test_aps.cpp gait/test_schedule.cpp gait/test_classify.cpp
               gait/test_contact_strip.cpp gait/test_transition.cpp
               LIBS pronk_gait)

# `pronk gait` end to end (runs the executable, so only where it is built).
if(TARGET pronk)
  pronk_add_test(test_cli_gait SOURCES gait/test_cli_gait.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 60)
  target_compile_definitions(test_cli_gait PRIVATE PRONK_EXE="$<TARGET_FILE:pronk>")
  add_dependencies(test_cli_gait pronk)
endif()
