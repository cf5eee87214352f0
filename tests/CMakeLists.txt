# One GoogleTest executable per test source. Each module registers its tests in
# tests/<module>.cmake with pronk_add_test(); label "unit" marks the fast ones that
# the sanitizer build also runs. Option TSAN marks the ones that exercise threads, which
# the ThreadSanitizer build (PRONK_TSAN) alone builds and labels "tsan"; TSAN_FILTER (a
# gtest filter) picks the cases it registers where the whole test is too slow under TSan.
include(GoogleTest)

function(pronk_add_test name)
  cmake_parse_arguments(T "UNIT;TSAN" "TIMEOUT;TSAN_FILTER" "SOURCES;LIBS" ${ARGN})
  # The sanitizer builds run only their own label; they need not compile the others.
  if(PRONK_SANITIZE AND NOT T_UNIT)
    return()
  endif()
  if(PRONK_TSAN AND NOT T_TSAN)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}"
                                             PRONK_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(T_UNIT)
    set(labels unit)
  else()
    set(labels slow)
  endif()
  # In the TSan build every test is a tsan test, and that is its one label: a list
  # ("slow;tsan") does not survive gtest_discover_tests, which splits it into LABELS slow
  # and a property named tsan.
  if(PRONK_TSAN)
    set(labels tsan)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(filter)
  if(PRONK_TSAN AND T_TSAN_FILTER)
    set(filter TEST_FILTER ${T_TSAN_FILTER})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60 ${filter})
endfunction()

# The fuzz build (PRONK_FUZZ) builds the fuzz targets; with PRONK_SANITIZE as well
# (scripts/test's build-asan/), the unit tests too, so one clang ASan + UBSan build serves
# the sanitized unit tests and the fuzz smoke.
if(PRONK_FUZZ)
  add_subdirectory(fuzz)
  if(NOT PRONK_SANITIZE)
    return()
  endif()
endif()

file(GLOB module_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${module_tests})
  include(${f})
endforeach()
