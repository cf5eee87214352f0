#pragma once
// How often the ranks of a farm say they are alive and how long a silence means a rank
// is lost. MPI (OpenMPI 4.1) does not report a dead peer on shared memory, so silence is
// the only sign every transport gives.
namespace pronk::parallel {

struct FarmOptions {
  double heartbeat_s = 1.0;
  double timeout_s = 30.0;
  // PRONK_MPI_TIMEOUT_S, if set to a positive number, replaces timeout_s (the fault
  // tests use a few seconds; a slow cluster file system may want more).
  static FarmOptions from_environment();
};

// threads <= 0: the cores this process may run on (its CPU affinity).
int resolve_threads(int threads);

}  // namespace pronk::parallel
