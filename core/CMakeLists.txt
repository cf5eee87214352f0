# pronk_core is the union of the core modules. Each module is its own static library
# so that its dependencies are explicit (gait needs nothing, sim needs Bullet, ...).
add_library(pronk_core INTERFACE)

foreach(module io random model gait motion control actuate estimate sim rollout preset optimize command)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    target_link_libraries(pronk_core INTERFACE pronk_${module})
  endif()
endforeach()

# Not part of pronk_core: only the programs that farm roll-outs out link it (the pronk
# executable, its tests), and only pronk_mpi_job links MPI.
add_subdirectory(parallel)
