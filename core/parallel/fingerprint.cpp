#include "parallel/fingerprint.h"

#include <fstream>
#include <iterator>

#include "model/robot_description.h"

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

Fingerprint fingerprint_of(const std::string& command, const std::filesystem::path& preset_path,
                           const std::filesystem::path& robot_dir) {
  Fingerprint f;
  // The executable's own bytes: two builds differ in them even from the same sources
  // when compilers or flags differ, which is what could change a roll-out.
  f.build = hash_file("/proc/self/exe");
  // The robot's description and URDF: every rank must roll out the same robot.
  const std::filesystem::path dir = robot_dir.empty() ? model::RobotModel::default_urdf_path().parent_path() : robot_dir;
  std::filesystem::path urdf = dir / "unreadable robot.json";
  try {
    urdf = model::load_description(dir).urdf;
  } catch (const model::ModelError&) {
  }
  f.model = hash_bytes(std::to_string(hash_file(urdf)), hash_file(dir / model::kRobotDescriptionFile));
  f.job = hash_bytes(command + '\0');
  f.job = hash_bytes(std::to_string(hash_file(preset_path)), f.job);
  f.job_name = command + " " + preset_path.string();
  return f;
}

}  // namespace pronk::parallel
