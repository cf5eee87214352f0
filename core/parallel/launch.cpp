// How a process knows that a launcher started it as a rank, without starting MPI: a
// plain `pronk` must not initialize MPI (OpenMPI's singleton start spawns a daemon).
#include <cstdlib>

#include "parallel/mpi_job.h"

namespace pronk::parallel {

bool launched_as_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace pronk::parallel
