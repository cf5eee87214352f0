# libFuzzer targets, one per reader of outside data (PRONK_FUZZ builds, clang). Each links
# only the library it fuzzes; tests/fuzz/smoke.sh runs them on corpus/<target>/ and
# docs/results.md ("Fuzzing (issue 14)") records the long runs.
set(fuzz_targets)
function(pronk_add_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")
  set(fuzz_targets ${fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

pronk_add_fuzz(fuzz_preset LIBS pronk_preset)
pronk_add_fuzz(fuzz_checkpoint LIBS pronk_preset pronk_optimize nlohmann_json::nlohmann_json)
pronk_add_fuzz(fuzz_history LIBS pronk_optimize)
pronk_add_fuzz(fuzz_urdf LIBS pronk_model)
pronk_add_fuzz(fuzz_robot LIBS pronk_model)
pronk_add_fuzz(fuzz_gait LIBS pronk_gait)
# A short real optimization (one generation) whose checkpoint and history seed the corpus.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE pronk_preset pronk_optimize nlohmann_json::nlohmann_json)
target_compile_definitions(fuzz_make_seeds PRIVATE PRONK_SOURCE_DIR="${PRONK_SOURCE_DIR}")

add_custom_target(pronk_fuzz_targets DEPENDS ${fuzz_targets})
