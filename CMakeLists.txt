cmake_minimum_required(VERSION 3.25)
project(pronk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The sanitizer build (scripts/test builds it in build-asan/) only needs the core
# library and its fast unit tests; GL, video and the GUI stay out of it.
option(PRONK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PRONK_CORE_ONLY "Build only pronk_core and its unit tests" OFF)
# The libFuzzer build (tests/fuzz/, scripts/test builds it in build-fuzz/ with clang and
# PRONK_CORE_ONLY): the libraries get coverage instrumentation and ASan + UBSan, the
# fuzz_* targets link libFuzzer's main; the normal test suite is not built there.
option(PRONK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(PRONK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PRONK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PRONK_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(GTest REQUIRED)
# Double precision Bullet: the float64 libraries come with BT_USE_DOUBLE_PRECISION in
# their cflags; mixing them with the float build corrupts memory silently.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Roll-outs across the ranks of an MPI job (mpirun, srun): on when MPI is found, and a
# build without it still runs everything in one process.
if(NOT DEFINED PRONK_WITH_MPI OR PRONK_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
option(PRONK_WITH_MPI "Farm roll-outs out to the ranks of an MPI job (OpenMPI)" ${MPI_C_FOUND})
if(PRONK_WITH_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "PRONK_WITH_MPI is on but no MPI was found: install libopenmpi-dev or pass -DPRONK_WITH_MPI=OFF")
endif()
message(STATUS "pronk: MPI roll-out farm ${PRONK_WITH_MPI}")

# Where the robot model and presets live, for tests and for the installed-less binary.
set(PRONK_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

enable_testing()
add_subdirectory(core)
if(NOT PRONK_CORE_ONLY)
  foreach(dir render app bench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
add_subdirectory(tests)
