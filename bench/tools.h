#pragma once
// Developer tools of pronk_bench that print figures rather than run Google Benchmark.
// `pronk_bench NAME args...` calls the tool registered under NAME in main.cpp.
namespace pronk::bench {
int run_cmaes_tool(int argc, char** argv);   // tool_cmaes.cpp
}
