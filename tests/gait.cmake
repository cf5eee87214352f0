# APS gait pattern: validation, schedule and clock, classification and diagram.
pronk_add_test(test_gait UNIT SOURCES gait/test_aps.cpp gait/test_schedule.cpp gait/test_classify.cpp
               LIBS pronk_gait)
