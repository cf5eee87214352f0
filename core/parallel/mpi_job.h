#pragma once
// Whether this process is one rank of an MPI job, and its Channel if so. The only MPI
// code of pronk lives behind this header (mpi_job.cpp; mpi_job_absent.cpp in a build
// without PRONK_WITH_MPI).
#include <memory>

#include "parallel/channel.h"

namespace pronk::parallel {

// True when a launcher started this process as a rank: mpirun (OMPI_COMM_WORLD_SIZE),
// or Slurm's srun (PMIX_RANK, PMI_RANK).
bool launched_as_rank();

// Starts MPI when launched_as_rank() and returns the job's channel (its destructor ends
// MPI); null for a plain process, so `pronk` without mpirun never touches MPI. Throws
// FarmError when launched as a rank of several but built without MPI (every rank would
// run the whole command on its own and write the same files).
std::unique_ptr<Channel> join_mpi_job(int& argc, char**& argv);

// Whether this build can run as an MPI job (PRONK_WITH_MPI).
bool built_with_mpi();

}  // namespace pronk::parallel
