pronk_add_test(test_world UNIT SOURCES sim/test_world.cpp sim/standing.cpp LIBS pronk_sim)
