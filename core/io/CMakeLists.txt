# pronk_io: atomic file writes (presets, checkpoints, videos), shared by core and render,
# reading outside data with a size cap, and one-line error messages that quote it.
add_library(pronk_io STATIC atomic_file.cpp one_line.cpp read_file.cpp json_depth.cpp)
target_include_directories(pronk_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
