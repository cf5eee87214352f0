# Atomic writes under faults: a full disk, a read-only folder, leftovers of killed writers.
pronk_add_test(test_atomic_file UNIT SOURCES io/test_atomic_file.cpp LIBS pronk_io)
# Reading outside data: one-line messages that quote it, whole files with a size cap.
pronk_add_test(test_io_read UNIT SOURCES io/test_read.cpp LIBS pronk_io)
