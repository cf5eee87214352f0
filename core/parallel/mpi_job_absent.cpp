// A build without MPI (PRONK_WITH_MPI off): pronk runs as a plain process, and refuses
// to be one of several ranks, which would each run the whole command on their own.
#include <cstdlib>
#include <string>

#include "parallel/mpi_job.h"

namespace pronk::parallel {

bool built_with_mpi() { return false; }

std::unique_ptr<Channel> join_mpi_job(int&, char**&) {
  if (!launched_as_rank()) return nullptr;
  int ranks = 0;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"})
    if (const char* v = std::getenv(name); v && ranks == 0) ranks = std::atoi(v);
  if (ranks > 1)
    throw FarmError("this pronk was built without MPI (PRONK_WITH_MPI off), so it cannot be one of " +
                    std::to_string(ranks) + " ranks: run it without mpirun or srun, or rebuild it with libopenmpi-dev");
  return nullptr;
}

}  // namespace pronk::parallel
