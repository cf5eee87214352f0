#pragma once
// Runs the pronk executable (or any command) for CLI tests: exit status, stdout, stderr.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace pronk::test {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string pronk_exe() { return std::string(PRONK_BINARY_DIR) + "/app/pronk"; }

inline CommandResult run_command(const std::string& command) {
  const auto err_file = std::filesystem::temp_directory_path() /
                        ("pronk_cli_err_" + std::to_string(::getpid()) + ".txt");
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>" + err_file.string()).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
}

inline CommandResult run_pronk(const std::string& args) { return run_command(pronk_exe() + " " + args); }

// A run that failed only because this build has no MuJoCo (--engine mujoco): the test
// skips rather than fails.
inline bool lacks_mujoco(const CommandResult& r) {
  return r.status != 0 && r.err.find("this build has no MuJoCo") != std::string::npos;
}

}  // namespace pronk::test
