add_library(pronk_sim STATIC
  world.cpp
  bullet_engine.cpp
)
target_include_directories(pronk_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
# Bullet and MuJoCo stay private: their headers never reach users of world.h. The
# double-precision define travels with the float64 libraries' pkg-config cflags.
target_link_libraries(pronk_sim PUBLIC pronk_model PRIVATE PkgConfig::BULLET)
# MuJoCo (Debian's libmujoco-dev 2.2.2), the second engine: optional.
if(PRONK_WITH_MUJOCO)
  target_sources(pronk_sim PRIVATE mujoco_engine.cpp)
  target_link_libraries(pronk_sim PRIVATE pronk_mujoco_lib)
else()
  target_sources(pronk_sim PRIVATE mujoco_absent.cpp)
endif()
