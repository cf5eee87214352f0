# One GoogleTest executable per test source. Each module registers its tests in
# tests/<module>.cmake with pronk_add_test(); label "unit" marks the fast ones that
# the sanitizer build also runs.
include(GoogleTest)

function(pronk_add_test name)
  cmake_parse_arguments(T "UNIT" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  # The sanitizer build runs only the fast unit tests; it need not compile the others.
  if(PRONK_SANITIZE AND NOT T_UNIT)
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
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The fuzz build (PRONK_FUZZ) builds the fuzz targets only.
if(PRONK_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

file(GLOB module_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${module_tests})
  include(${f})
endforeach()
