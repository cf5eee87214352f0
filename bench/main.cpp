// pronk_bench: `pronk_bench [google-benchmark flags]` runs the benchmarks;
// `pronk_bench cmaes ...` runs the CMA-ES convergence tool (see tools.h).
#include <benchmark/benchmark.h>

#include <cstring>

#include "tools.h"

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "cmaes") == 0) return pronk::bench::run_cmaes_tool(argc - 1, argv + 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
