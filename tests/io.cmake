# Atomic writes under faults: a full disk, a read-only folder, leftovers of killed writers.
pronk_add_test(test_atomic_file UNIT SOURCES io/test_atomic_file.cpp LIBS pronk_io)
