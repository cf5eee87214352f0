pronk_add_test(test_random UNIT SOURCES random/test_random.cpp LIBS pronk_random)
