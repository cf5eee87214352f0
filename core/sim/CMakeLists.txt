add_library(pronk_sim STATIC
  world.cpp
)
target_include_directories(pronk_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
# Bullet stays private: its headers never reach users of world.h. The double-precision
# define travels with the float64 libraries' pkg-config cflags.
target_link_libraries(pronk_sim PUBLIC pronk_model PRIVATE PkgConfig::BULLET)
