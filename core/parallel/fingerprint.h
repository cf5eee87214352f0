#pragma once
// What every rank of a job must share before any work: the same pronk build, robot
// model file and job (command and preset text). A rank with another build or preset
// would compute other roll-outs and change the results silently, so rank 0 refuses to
// start instead (coordinator.h).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace pronk::parallel {

struct Fingerprint {
  std::uint64_t build = 0;   // the bytes of this executable
  std::uint64_t model = 0;   // the robot model file (URDF)
  std::uint64_t job = 0;     // the command and the bytes of its preset file
  std::string job_name;      // "optimize presets/x.json", for messages
  bool operator==(const Fingerprint&) const = default;
};

// FNV-1a, 64 bits: a checksum between cooperating ranks, not a defence against forgery.
std::uint64_t hash_bytes(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);
// The file's bytes; a file that cannot be read hashes as its path (rank 0 reports the
// error when it reads the file itself).
std::uint64_t hash_file(const std::filesystem::path& path);

// This process's fingerprint for `command` on `preset_path` with the robot of `robot_dir`
// (empty: StarlETH).
Fingerprint fingerprint_of(const std::string& command, const std::filesystem::path& preset_path,
                           const std::filesystem::path& robot_dir = {});

}  // namespace pronk::parallel
