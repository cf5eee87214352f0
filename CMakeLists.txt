cmake_minimum_required(VERSION 3.25)
project(pronk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The sanitizer build (scripts/test builds it in build-asan/, with PRONK_FUZZ) only needs
# the core library and its fast unit tests; GL, video and the GUI stay out of it.
option(PRONK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PRONK_CORE_ONLY "Build only pronk_core and its unit tests" OFF)
# The ThreadSanitizer build (scripts/test builds it in build-tsan/): the core, the GUI's
# window-free logic (pronk_gui_logic: the background optimizer and stress runs, the live
# simulation) and only the tests labelled tsan, which exercise their threads.
option(PRONK_TSAN "Build with ThreadSanitizer: the threaded code and its tests only" OFF)
if(PRONK_TSAN AND PRONK_SANITIZE)
  message(FATAL_ERROR "PRONK_TSAN and PRONK_SANITIZE cannot be combined: ThreadSanitizer excludes AddressSanitizer")
endif()
# The libFuzzer build (tests/fuzz/, clang, with PRONK_CORE_ONLY): the libraries get
# coverage instrumentation and ASan + UBSan, the fuzz_* targets link libFuzzer's main; the
# normal test suite is not built there unless PRONK_SANITIZE is on too, as in the
# build-asan/ of scripts/test, which serves the sanitized unit tests and the fuzz smoke.
option(PRONK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(PRONK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PRONK_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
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
# MuJoCo, the second physics engine (simulation.engine "mujoco", --engine): on when
# Debian's libmujoco-dev is found.
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which only libqhull-dev
# installs and pronk does not need: find the header and the library directly.
set(mujoco_FOUND OFF)
if(NOT DEFINED PRONK_WITH_MUJOCO OR PRONK_WITH_MUJOCO)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY mujoco)
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    set(mujoco_FOUND ON)
    add_library(pronk_mujoco_lib UNKNOWN IMPORTED)
    set_target_properties(pronk_mujoco_lib PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
                                                      INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
  endif()
endif()
option(PRONK_WITH_MUJOCO "Build the MuJoCo physics engine (libmujoco-dev)" ${mujoco_FOUND})
if(PRONK_WITH_MUJOCO AND NOT mujoco_FOUND)
  message(FATAL_ERROR "PRONK_WITH_MUJOCO is on but MuJoCo was not found: install libmujoco-dev or pass -DPRONK_WITH_MUJOCO=OFF")
endif()
message(STATUS "pronk: MuJoCo engine ${PRONK_WITH_MUJOCO}")
# Python bindings (python/, module `pronk` in ${build}/python): on when pybind11 and
# Debian's Python 3 development files are found. Python3_EXECUTABLE defaults to Debian's
# /usr/bin/python3, not whatever python3 is first in PATH (a pyenv one has no numpy).
if(NOT PRONK_CORE_ONLY AND NOT PRONK_SANITIZE AND (NOT DEFINED PRONK_WITH_PYTHON OR PRONK_WITH_PYTHON))
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  set(pronk_python_default ON)
else()
  set(pronk_python_default OFF)
endif()
option(PRONK_WITH_PYTHON "Build the Python module pronk (pybind11) into build/python" ${pronk_python_default})
if(PRONK_WITH_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "PRONK_WITH_PYTHON is on but pybind11 or the Python 3 headers were not found: install pybind11-dev and python3-dev or pass -DPRONK_WITH_PYTHON=OFF")
endif()
message(STATUS "pronk: Python bindings ${PRONK_WITH_PYTHON}")
# A Python module is a shared object: the static libraries it links must be position
# independent. The executables are PIE already (Debian's g++ default), so this changes
# little for them; -fno-semantic-interposition keeps calls inside a library inlinable.
if(PRONK_WITH_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# Where the robot model and presets live, for tests and for the installed-less binary.
set(PRONK_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

enable_testing()
add_subdirectory(core)
if(PRONK_TSAN)
  # Only pronk_gui_logic of the app: app/gui/CMakeLists.txt stops after it.
  add_subdirectory(app/gui)
elseif(NOT PRONK_CORE_ONLY)
  foreach(dir render app bench python)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
add_subdirectory(tests)
