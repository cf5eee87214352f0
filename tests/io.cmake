# Reading outside data: one-line messages that quote it, whole files with a size cap.
pronk_add_test(test_io_read UNIT SOURCES io/test_read.cpp LIBS pronk_io)
