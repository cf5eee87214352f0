find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)  # command lines of the tool_*.cpp tools
# pronk_bench: Google Benchmark programs (bench_*.cpp) plus developer tools that
# print figures (tool_*.cpp, dispatched by name in main.cpp). Not run by CI.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pronk_bench ${bench_sources})
target_link_libraries(pronk_bench PRIVATE pronk_core benchmark::benchmark CLI11::CLI11)
# The GUI's input queue (bench_input_queue.cpp).
target_link_libraries(pronk_bench PRIVATE pronk_gui)
target_compile_definitions(pronk_bench PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")
# The plain-MuJoCo comparison of bench_physics.cpp (issue 11's 1.2x target).
if(PRONK_WITH_MUJOCO)
  target_link_libraries(pronk_bench PRIVATE pronk_mujoco_lib)
  target_compile_definitions(pronk_bench PRIVATE PRONK_BENCH_MUJOCO)
endif()
