#include "parallel/farm_options.h"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace pronk::parallel {

FarmOptions FarmOptions::from_environment() {
  FarmOptions o;
  if (const char* v = std::getenv("PRONK_MPI_TIMEOUT_S")) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (end != v && *end == '\0' && s > 0) o.timeout_s = s;
  }
  // Several heartbeats per timeout, so one late beat is no loss.
  o.heartbeat_s = std::min(o.heartbeat_s, o.timeout_s / 4);
  return o;
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  // The cores this process may run on: mpirun binds each rank to one core (two or fewer
  // ranks) or a socket, and Slurm to its --cpus-per-task; more threads would only queue.
  cpu_set_t cpus;
  if (::sched_getaffinity(0, sizeof cpus, &cpus) == 0 && CPU_COUNT(&cpus) > 0) return CPU_COUNT(&cpus);
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace pronk::parallel
