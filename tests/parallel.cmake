# The roll-out farm (core/parallel/): the wire format (fast), and rank 0 with worker
# ranks as threads over an in-memory channel, rolling out for real (slow).
pronk_add_test(test_wire UNIT SOURCES parallel/test_wire.cpp LIBS pronk_parallel pronk_optimize)
pronk_add_test(test_farm TSAN SOURCES parallel/test_farm.cpp LIBS pronk_parallel pronk_optimize nlohmann_json::nlohmann_json)
