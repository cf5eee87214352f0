# The physics: each World test in each engine (Bullet, and MuJoCo when built), and the
# two engines against each other.
pronk_add_test(test_world UNIT SOURCES sim/test_world.cpp sim/standing.cpp LIBS pronk_sim)
pronk_add_test(test_engines UNIT SOURCES sim/test_engines.cpp sim/standing.cpp LIBS pronk_sim)
