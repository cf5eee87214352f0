#pragma once
// A scratch folder for one test process, in the build tree: PRONK_BINARY_DIR/<stem>_<pid>
// (CTest runs test processes in parallel). Made on first use and removed when the process
// ends, so runs do not pile folders up in the build.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace pronk::test {

inline std::filesystem::path process_temp_dir_path(const char* stem) {
  return std::filesystem::path(PRONK_BINARY_DIR) / (std::string(stem) + "_" + std::to_string(::getpid()));
}

// `Stem` is a template argument so that the exit handler, which takes no arguments, knows it.
template <const char* Stem>
std::filesystem::path process_temp_dir() {
  static const bool made = [] {
    std::filesystem::create_directories(process_temp_dir_path(Stem));
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(process_temp_dir_path(Stem), ec);
    });
    return true;
  }();
  (void)made;
  return process_temp_dir_path(Stem);
}

}  // namespace pronk::test
