# pronk_random: the seeded, library-independent random source shared by CMA-ES and the
# sensor-noise model, so that every roll-out is a pure function of its seed.
add_library(pronk_random STATIC random.cpp)
target_include_directories(pronk_random PUBLIC ${PROJECT_SOURCE_DIR}/core)
