# Preset files: round trip, atomic save, field-level errors.
pronk_add_test(test_preset UNIT SOURCES preset/test_preset.cpp preset/test_preset_outside_data.cpp LIBS pronk_preset)
