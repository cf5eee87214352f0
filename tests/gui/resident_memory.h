#pragma once
// The process's resident memory, for the monkey test's and the soak's memory report.
#include <unistd.h>

#include <cstdio>

namespace pronk::test {

inline double resident_memory_mb() {
  long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  const int n = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return n == 2 ? double(pages_resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0.0;
}

}  // namespace pronk::test
