# pronk_parallel: roll-outs across the ranks of a job (rank 0 coordinates and rolls out,
# the others roll out), over an abstract Channel; free of MPI so its tests run anywhere.
add_library(pronk_parallel STATIC
  fingerprint.cpp
  wire.cpp
  protocol.cpp
  farm_options.cpp
  coordinator.cpp
  worker.cpp
  launch.cpp
)
target_include_directories(pronk_parallel PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pronk_parallel PUBLIC pronk_rollout pronk_model PRIVATE TBB::tbb)

# pronk_mpi_job: the Channel over MPI (PRONK_WITH_MPI), or the refusal to run as one of
# several ranks without it. The only target that sees MPI.
if(PRONK_WITH_MPI)
  add_library(pronk_mpi_job STATIC mpi_job.cpp)
  target_link_libraries(pronk_mpi_job PRIVATE MPI::MPI_C)
  # The C API from C++: without these, mpi.h pulls in the removed C++ bindings.
  target_compile_definitions(pronk_mpi_job PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  add_library(pronk_mpi_job STATIC mpi_job_absent.cpp)
endif()
target_link_libraries(pronk_mpi_job PUBLIC pronk_parallel)
