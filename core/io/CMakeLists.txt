# pronk_io: atomic file writes (presets, checkpoints, videos), shared by core and render.
add_library(pronk_io STATIC atomic_file.cpp)
target_include_directories(pronk_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
