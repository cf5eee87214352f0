#include "parallel/fingerprint.h"

#include <fstream>
#include <iterator>

#include "model/robot_model.h"

namespace pronk::parallel {

std::uint64_t hash_bytes(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t hash_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return hash_bytes("unreadable:" + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  return hash_bytes(bytes);
}

Fingerprint fingerprint_of(const std::string& command, const std::filesystem::path& preset_path) {
  Fingerprint f;
  // The executable's own bytes: two builds differ in them even from the same sources
  // when compilers or flags differ, which is what could change a roll-out.
  f.build = hash_file("/proc/self/exe");
  f.model = hash_file(model::RobotModel::default_urdf_path());
  f.job = hash_bytes(command + '\0');
  f.job = hash_bytes(std::to_string(hash_file(preset_path)), f.job);
  f.job_name = command + " " + preset_path.string();
  return f;
}

}  // namespace pronk::parallel
