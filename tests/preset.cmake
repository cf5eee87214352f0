# Preset files: round trip, atomic save, field-level errors; scaling onto another robot.
pronk_add_test(test_preset UNIT SOURCES preset/test_preset.cpp preset/test_preset_outside_data.cpp
               preset/test_scale.cpp preset/test_family_preset.cpp LIBS pronk_preset pronk_command)
